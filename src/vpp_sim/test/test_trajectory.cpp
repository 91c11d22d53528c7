// Trajectory validation codes and sampling.
#include <gtest/gtest.h>

#include <cmath>

#include "vpp_sim/trajectory.h"

using namespace vpp_sim;

namespace {

std::vector<vpp_world::JointLimit> limits() {
  std::vector<vpp_world::JointLimit> l;
  for (const auto& n : vpp_world::armJointNames()) l.push_back({n, -2.0, 2.0, 1.5, 100});
  return l;
}

JointTrajectory simple(double t = 2.0, double q = 0.5) {
  JointTrajectory tr;
  tr.joint_names = vpp_world::armJointNames();
  tr.points.push_back(TrajectoryPoint{std::vector<double>(7, q), {}, t});
  return tr;
}

TrajectoryError check(const JointTrajectory& tr, const ArmVector& current = {}) {
  ArmTrajectory out;
  return validateTrajectory(tr, limits(), current, current, {}, ValidationOptions{}, &out).code;
}

}  // namespace

TEST(Trajectory, AcceptsAValidTrajectoryInAnyJointOrder) {
  JointTrajectory tr = simple();
  std::swap(tr.joint_names[0], tr.joint_names[6]);
  tr.points[0].positions[0] = 0.1;  // now iiwa_joint_7
  ArmTrajectory out;
  const Verdict v = validateTrajectory(tr, limits(), {}, {}, {}, ValidationOptions{}, &out);
  ASSERT_TRUE(v.ok()) << v.message;
  EXPECT_DOUBLE_EQ(out.finalPositions()[6], 0.1);
  EXPECT_DOUBLE_EQ(out.finalPositions()[0], 0.5);
  EXPECT_DOUBLE_EQ(out.duration(), 2.0);
}

TEST(Trajectory, EachMalformedTrajectoryHasItsCode) {
  JointTrajectory unknown = simple();
  unknown.joint_names[3] = "elbow";
  EXPECT_EQ(check(unknown), TrajectoryError::kInvalidJoints);
  JointTrajectory twice = simple();
  twice.joint_names[3] = twice.joint_names[2];
  EXPECT_EQ(check(twice), TrajectoryError::kInvalidJoints);
  JointTrajectory missing = simple();
  missing.joint_names.pop_back();
  missing.points[0].positions.pop_back();
  EXPECT_EQ(check(missing), TrajectoryError::kInvalidJoints);
  JointTrajectory empty = simple();
  empty.points.clear();
  EXPECT_EQ(check(empty), TrajectoryError::kInvalidGoal);
  JointTrajectory short_point = simple();
  short_point.points[0].positions.pop_back();
  EXPECT_EQ(check(short_point), TrajectoryError::kInvalidGoal);
  JointTrajectory nan = simple();
  nan.points[0].positions[2] = std::nan("");
  EXPECT_EQ(check(nan), TrajectoryError::kInvalidGoal);
  JointTrajectory huge = simple();
  huge.points[0].positions[2] = 1e30;
  EXPECT_EQ(check(huge), TrajectoryError::kLimitViolation);
  JointTrajectory times = simple();
  times.points.push_back(times.points[0]);  // same time twice
  EXPECT_EQ(check(times), TrajectoryError::kNonIncreasingTimes);
  JointTrajectory negative = simple(-1.0);
  EXPECT_EQ(check(negative), TrajectoryError::kNonIncreasingTimes);
  JointTrajectory beyond = simple(2.0, 2.5);
  EXPECT_EQ(check(beyond), TrajectoryError::kLimitViolation);
  JointTrajectory fast_v = simple();
  fast_v.points[0].velocities = std::vector<double>(7, 3.0);
  EXPECT_EQ(check(fast_v), TrajectoryError::kLimitViolation);
  JointTrajectory far_now = simple(0.0, 0.5);  // at time 0, 0.5 rad away
  EXPECT_EQ(check(far_now), TrajectoryError::kStartTooFar);
  JointTrajectory too_quick = simple(0.1, 0.5);  // 5 rad/s needed from the start
  EXPECT_EQ(check(too_quick), TrajectoryError::kStartTooFar);
  JointTrajectory jump = simple(1.0, 0.5);
  jump.points.push_back(TrajectoryPoint{std::vector<double>(7, -1.5), {}, 1.5});  // 4 rad/s
  EXPECT_EQ(check(jump), TrajectoryError::kLimitViolation);
}

TEST(Trajectory, HermiteSamplingPassesThroughItsKnots) {
  ArmTrajectory t;
  t.start(ArmVector{}, ArmVector{});
  ArmVector q1, v1, q2, v2;
  q1.fill(0.4);
  v1.fill(0.3);
  q2.fill(1.0);
  v2.fill(0.0);
  t.addPoint(1.0, q1, &v1);
  t.addPoint(3.0, q2, &v2);
  ArmVector q, qd;
  t.sample(1.0, &q, &qd);
  EXPECT_NEAR(q[0], 0.4, 1e-12);
  EXPECT_NEAR(qd[0], 0.3, 1e-12);
  t.sample(0.0, &q, &qd);
  EXPECT_NEAR(q[0], 0.0, 1e-12);
  t.sample(10.0, &q, &qd);
  EXPECT_NEAR(q[0], 1.0, 1e-12);
  EXPECT_NEAR(qd[0], 0.0, 1e-12);
  // Velocity is the derivative of position.
  ArmVector qa, qb;
  t.sample(2.0 - 1e-6, &qa, &qd);
  t.sample(2.0 + 1e-6, &qb, &qd);
  t.sample(2.0, &q, &qd);
  EXPECT_NEAR((qb[0] - qa[0]) / 2e-6, qd[0], 1e-6);
}

// Two cases test/fuzz/fuzz_trajectory found: both asked the controller for far more than
// the velocity limit (1.5 rad/s here) while the validator accepted them.
TEST(Trajectory, ASegmentFarShorterThanAStepMayNotOutrunTheVelocityLimit) {
  JointTrajectory tr = simple(1e-12, 1e-9);  // 1e-9 rad in 1e-12 s: 1000 rad/s
  EXPECT_EQ(check(tr), TrajectoryError::kStartTooFar);
  tr.points[0] = TrajectoryPoint{std::vector<double>(7, 0.0), {}, 1.0};
  tr.points.push_back(TrajectoryPoint{std::vector<double>(7, 1e-9), {}, 1.0 + 1e-12});
  EXPECT_EQ(check(tr), TrajectoryError::kLimitViolation);
}

TEST(Trajectory, ASinglePointAtTimeZeroIsReachedWithinTheVelocityLimit) {
  JointTrajectory tr = simple(0.0, 0.015);  // within start_tolerance (0.02 rad) of the arm
  ArmTrajectory out;
  const Verdict v = validateTrajectory(tr, limits(), {}, {}, {}, ValidationOptions{}, &out);
  ASSERT_TRUE(v.ok()) << v.message;
  EXPECT_NEAR(out.duration(), 0.015 / 1.5, 1e-12);
  ArmVector q, qd;
  out.sample(0.5 * out.duration(), &q, &qd);
  EXPECT_LE(std::abs(qd[0]), 1.5 + 1e-9);
  EXPECT_DOUBLE_EQ(out.finalPositions()[0], 0.015);
}

TEST(Trajectory, TheAccelerationLimitAppliesToTheClientsSplineFromItsPointAtTimeZero) {
  ValidationOptions o;
  o.max_acceleration = 10;
  auto trajectory = [](double start, double end, double seconds) {
    JointTrajectory tr;
    tr.joint_names = vpp_world::armJointNames();
    tr.points.push_back(TrajectoryPoint{std::vector<double>(7, start), std::vector<double>(7, 0.0), 0.0});
    tr.points.push_back(TrajectoryPoint{std::vector<double>(7, end), std::vector<double>(7, 0.0), seconds});
    return tr;
  };
  ArmTrajectory out;
  // Planned from the measured state, 0.015 rad from the setpoint: its own spline moves 0.01
  // rad in 0.1 s at 6 rad/s^2 (the step from the setpoint would need 15 more).
  Verdict v = validateTrajectory(trajectory(0.015, 0.025, 0.1), limits(), {}, {}, {}, o, &out);
  EXPECT_TRUE(v.ok()) << v.message;
  v = validateTrajectory(trajectory(0.015, 0.035, 0.1), limits(), {}, {}, {}, o, &out);  // 12 rad/s^2
  EXPECT_EQ(v.code, TrajectoryError::kLimitViolation);
  EXPECT_NE(v.message.find("accelerate"), std::string::npos) << v.message;
}

// The spline leaves the arm's setpoint, not the client's point at
// time 0, so a first segment fine from that point may be far too fast from the setpoint.
TEST(Trajectory, TheFirstSegmentIsWithinTheVelocityLimitFromTheArmsSetpoint) {
  JointTrajectory tr = simple(0.0, 0.0);                                         // at the measured position
  tr.points.push_back(TrajectoryPoint{std::vector<double>(7, 1e-4), {}, 1e-4});  // 1 rad/s from it
  ArmVector setpoint;
  setpoint.fill(0.004);  // 4 mrad of tracking error: 39 rad/s from here
  ArmTrajectory out;
  EXPECT_EQ(validateTrajectory(tr, limits(), {}, setpoint, {}, ValidationOptions{}, &out).code,
            TrajectoryError::kStartTooFar);
  EXPECT_TRUE(validateTrajectory(tr, limits(), {}, {}, {}, ValidationOptions{}, &out).ok());
}

TEST(Trajectory, FinerReasonsReachAClientAsInvalidGoal) {
  EXPECT_EQ(controlMsgsErrorCode(TrajectoryError::kOk), 0);
  EXPECT_EQ(controlMsgsErrorCode(TrajectoryError::kInvalidJoints), -2);
  EXPECT_EQ(controlMsgsErrorCode(TrajectoryError::kOldHeaderTimestamp), -3);
  EXPECT_EQ(controlMsgsErrorCode(TrajectoryError::kPathTolerance), -4);
  EXPECT_EQ(controlMsgsErrorCode(TrajectoryError::kGoalTolerance), -5);
  for (TrajectoryError e : {TrajectoryError::kNonIncreasingTimes, TrajectoryError::kLimitViolation,
                            TrajectoryError::kStartTooFar}) {
    EXPECT_EQ(controlMsgsErrorCode(e), -1);
    EXPECT_FALSE(finerReason(e).empty());
  }
  EXPECT_TRUE(finerReason(TrajectoryError::kInvalidGoal).empty());
}

TEST(Trajectory, JointTolerancesOverrideTheDefaultsByNameZeroKeepsNegativeDisables) {
  const TrackingTolerances defaults = TrackingTolerances::uniform(0.1, 0.002, 1.0);
  TrackingTolerances t;
  std::vector<JointToleranceSpec> path = {{"iiwa_joint_3", 0.05, 0.2, 0}, {"iiwa_joint_5", -1, 0, 0}};
  std::vector<JointToleranceSpec> goal = {{"iiwa_joint_1", 0, -1, 0}, {"iiwa_joint_7", 0.01, 0, 0}};
  ASSERT_TRUE(resolveTolerances(path, goal, 0.5, limits(), defaults, &t).ok());
  EXPECT_DOUBLE_EQ(t.path_position[2], 0.05);
  EXPECT_DOUBLE_EQ(t.path_velocity[2], 0.2);
  EXPECT_TRUE(std::isinf(t.path_position[4]));
  EXPECT_DOUBLE_EQ(t.path_position[0], 0.1);  // not named: the default
  EXPECT_DOUBLE_EQ(t.goal_position[0], 0.002);
  EXPECT_TRUE(std::isinf(t.goal_velocity[0]));
  EXPECT_DOUBLE_EQ(t.goal_position[6], 0.01);
  EXPECT_DOUBLE_EQ(t.goal_time, 0.5);
  ASSERT_TRUE(resolveTolerances({}, {}, 0.0, limits(), defaults, &t).ok());
  EXPECT_DOUBLE_EQ(t.goal_time, 1.0);  // 0: the default
  EXPECT_EQ(resolveTolerances({{"elbow", 0.1, 0, 0}}, {}, 0, limits(), defaults, &t).code,
            TrajectoryError::kInvalidJoints);
  EXPECT_EQ(resolveTolerances({}, {{"iiwa_joint_1", 0.1, 0, 0}, {"iiwa_joint_1", 0.2, 0, 0}}, 0, limits(),
                              defaults, &t)
                .code,
            TrajectoryError::kInvalidJoints);
  EXPECT_EQ(resolveTolerances({{"iiwa_joint_1", std::nan(""), 0, 0}}, {}, 0, limits(), defaults, &t).code,
            TrajectoryError::kInvalidGoal);
  EXPECT_EQ(resolveTolerances({}, {}, -1.0, limits(), defaults, &t).code, TrajectoryError::kInvalidGoal);
}

TEST(Trajectory, AStampSchedulesTheStartOrDropsThePointsAlreadyPast) {
  JointTrajectory tr = simple(2.0);
  tr.points.insert(tr.points.begin(), TrajectoryPoint{std::vector<double>(7, 0.2), {}, 1.0});
  double delay = -1;
  JointTrajectory now = tr;
  ASSERT_TRUE(scheduleTrajectory(0.0, 10.0, &now, &delay).ok());  // zero stamp: now
  EXPECT_EQ(delay, 0.0);
  EXPECT_EQ(now.points.size(), 2u);
  JointTrajectory later = tr;
  ASSERT_TRUE(scheduleTrajectory(12.5, 10.0, &later, &delay).ok());
  EXPECT_DOUBLE_EQ(delay, 2.5);
  EXPECT_EQ(later.points.size(), 2u);
  JointTrajectory late = tr;  // started 1.5 s ago: the first point is past
  ASSERT_TRUE(scheduleTrajectory(8.5, 10.0, &late, &delay).ok());
  EXPECT_EQ(delay, 0.0);
  ASSERT_EQ(late.points.size(), 1u);
  EXPECT_DOUBLE_EQ(late.points[0].time_from_start, 0.5);
  JointTrajectory old = tr;
  EXPECT_EQ(scheduleTrajectory(5.0, 10.0, &old, &delay).code, TrajectoryError::kOldHeaderTimestamp);
}
