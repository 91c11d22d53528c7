// Joint trajectories for the arm: validation against the URDF's limits (with the error
// codes of vpp_msgs/FollowJointTrajectory) and sampling in time.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vpp_world/robot_limits.h"

namespace vpp_sim {

using ArmVector = std::array<double, vpp_world::kArmJoints>;

// Values are those of vpp_msgs/FollowJointTrajectoryResult.
enum class TrajectoryError {
  kOk = 0,
  kInvalidGoal = -1,
  kInvalidJoints = -2,
  kOldHeaderTimestamp = -3,
  kPathTolerance = -4,
  kGoalTolerance = -5,
  kNonIncreasingTimes = -10,
  kLimitViolation = -11,
  kStartTooFar = -12,
  kPreempted = -13,
};

struct TrajectoryPoint {
  std::vector<double> positions;
  std::vector<double> velocities;  // empty, or one per joint
  double time_from_start = 0;      // s
};

// As received: joints in any order.
struct JointTrajectory {
  std::vector<std::string> joint_names;
  std::vector<TrajectoryPoint> points;
};

struct ValidationOptions {
  // A first point at time 0 must be this close to the current positions (rad).
  double start_tolerance = 0.02;
  // rad/s^2, every joint: a trajectory with velocities whose spline accelerates faster
  // anywhere is refused (0: unchecked); the spline is the client's, from its point at
  // time 0 when it has one (the step from the arm's setpoint to that point is within
  // start_tolerance and not checked). Position-only trajectories are linear, with
  // velocity steps at their knots, and are checked for velocity only.
  double max_acceleration = 0;
};

struct Verdict {
  TrajectoryError code = TrajectoryError::kOk;
  std::string message;
  bool ok() const { return code == TrajectoryError::kOk; }
};

// A validated trajectory in arm joint order, times from its start. Between points it is
// a cubic Hermite spline when the points carry velocities, linear otherwise; the first
// segment starts from the state given to start().
class ArmTrajectory {
 public:
  void start(const ArmVector& q, const ArmVector& qd);
  void addPoint(double t, const ArmVector& q, const ArmVector* qd);
  double duration() const { return knots_.empty() ? 0 : knots_.back().t; }
  void sample(double t, ArmVector* q, ArmVector* qd) const;
  const ArmVector& finalPositions() const { return knots_.back().q; }
  bool hermite() const { return hermite_; }
  // The largest |acceleration| of each joint over the whole spline (a cubic's is linear
  // in time, so the largest is at a segment's end); zeros for a linear trajectory.
  ArmVector peakAccelerations() const;

 private:
  struct Knot {
    double t;
    ArmVector q, qd;
  };
  std::vector<Knot> knots_;
  bool hermite_ = true;
};

// Checks `in` against the limits (arm order) and the current positions; on success
// fills `out` starting from (start_q, start_qd). The first failing rule decides the
// code: malformed (sizes, NaN, no points) -> kInvalidGoal; unknown, missing or repeated
// joints -> kInvalidJoints; times not strictly increasing -> kNonIncreasingTimes;
// positions or velocities beyond the limits -> kLimitViolation; a first point that
// cannot be reached from the current positions within the velocity limits (or at
// time 0 further than start_tolerance) -> kStartTooFar; a spline accelerating beyond
// max_acceleration -> kLimitViolation.
Verdict validateTrajectory(const JointTrajectory& in, const std::vector<vpp_world::JointLimit>& limits,
                           const ArmVector& current_q, const ArmVector& start_q, const ArmVector& start_qd,
                           const ValidationOptions& options, ArmTrajectory* out);

}  // namespace vpp_sim
