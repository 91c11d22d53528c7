// The simulator core against the simulator issue's figures: tracking, refusals, the
// velocity watchdog, grasping by friction, determinism, and the camera model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim_test_util.h"
#include "vpp_world/task_config.h"

using namespace vpp_sim;
using namespace vpp_sim_test;

namespace {

const ArmVector kObserve = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;

double maxAbsError(const ArmVector& a, const ArmVector& b) {
  double e = 0;
  for (int i = 0; i < 7; ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

std::vector<double> physicalState(const Simulator& sim) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  std::vector<double> s(d->qpos, d->qpos + m->nq);
  s.insert(s.end(), d->qvel, d->qvel + m->nv);
  s.insert(s.end(), d->qacc_warmstart, d->qacc_warmstart + m->nv);
  return s;
}

// Empty when bit-identical, else where the first difference is.
std::string firstDifference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return "sizes differ";
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) {
      return "element " + std::to_string(i) + ": " + std::to_string(a[i]) + " vs " + std::to_string(b[i]);
    }
  }
  return "";
}

}  // namespace

TEST(Simulator, FollowsATrajectoryToTheObservePoseAndHoldsWithin1mrad) {
  Simulator sim(projectScene(), kTestGl);
  uint64_t id = 0;
  ASSERT_TRUE(sim.followTrajectory(moveTo(kObserve, 3.0), &id).ok());
  EXPECT_EQ(runTrajectory(&sim, 6.0), TrajectoryStatus::State::kSucceeded) << sim.trajectoryStatus().message;
  runFor(&sim, 0.5);
  const double err = maxAbsError(sim.arm().q, kObserve);
  RecordProperty("rest_error_mrad", std::to_string(err * 1e3));
  EXPECT_LT(err, 1e-3) << "rest tracking error " << err << " rad";
}

// The trajectory's acceleration is fed forward through the mass matrix: braking at the
// motion node's 8 rad/s^2, the arm keeps to its setpoint (PD alone lagged 8 mrad behind it
// on this move).
TEST(Simulator, AtEightRadPerSecondSquaredTheArmKeepsToItsSetpointWithinHalfAMilliradian) {
  Simulator sim(projectScene(), kTestGl);
  ASSERT_TRUE(sim.followTrajectory(moveTo(kObserve, 3.0), nullptr).ok());
  ASSERT_EQ(runTrajectory(&sim, 6.0), TrajectoryStatus::State::kSucceeded);
  runFor(&sim, 0.5);
  const ArmVector from = sim.arm().q;
  ArmVector to = from;
  for (double& q : to) q += 0.3;  // within every joint's limits from q_ob
  const double d = maxAbsError(from, to);
  const double seconds = std::sqrt(6 * d / 8.0);  // one cubic, rest to rest: peak 6 d / T^2
  JointTrajectory t = moveTo(to, seconds);
  t.points.back().velocities.assign(7, 0.0);
  ASSERT_TRUE(sim.followTrajectory(t, nullptr).ok());
  // How far the arm is from its setpoint on the way, and from the end once there.
  const double t0 = sim.time();
  double worst = 0, lag = 0;
  while (sim.time() < t0 + seconds + 0.3) {
    const ArmVector before = sim.arm().q;
    sim.step();
    const ArmState a = sim.arm();
    lag = std::max(lag, maxAbsError(before, a.q_desired));
    if (sim.time() >= t0 + seconds) worst = std::max(worst, maxAbsError(sim.arm().q, to));
  }
  RecordProperty("end_error_mrad", std::to_string(worst * 1e3));
  RecordProperty("lag_mrad", std::to_string(lag * 1e3));
  EXPECT_EQ(sim.trajectoryStatus().state, TrajectoryStatus::State::kSucceeded)
      << sim.trajectoryStatus().message;
  EXPECT_LT(lag, 0.5e-3) << "behind its setpoint by " << lag << " rad";
  EXPECT_LT(worst, 0.5e-3) << "off the end by " << worst << " rad after a " << seconds << " s move of " << d
                           << " rad";
}

// Cancelled at full speed, the setpoint brakes to rest at stop_acceleration along the way it
// was going (joint_trajectory_controller's stop trajectory) and the arm follows it; holding
// where the arm was would have stopped it at some 70 rad/s^2 (faults.test measured that).
TEST(Simulator, ACancelledTrajectoryBrakesToRestAtTheStopAcceleration) {
  Simulator sim(projectScene(), kTestGl);
  ASSERT_TRUE(sim.followTrajectory(moveTo(kObserve, 3.0), nullptr).ok());
  ASSERT_EQ(runTrajectory(&sim, 6.0), TrajectoryStatus::State::kSucceeded);
  ArmVector to = kObserve;
  to[0] += 1.5;
  ASSERT_TRUE(sim.followTrajectory(moveTo(to, 1.5), nullptr).ok());
  runFor(&sim, 0.75);  // the middle of the move: A1 at 1 rad/s
  const ArmVector v0 = sim.arm().qd_desired, q0 = sim.arm().q_desired;
  ASSERT_GT(v0[0], 0.9);
  sim.cancelTrajectory("a test");
  EXPECT_EQ(sim.trajectoryStatus().state, TrajectoryStatus::State::kPreempted);
  const double a = projectScene().sim.controller.stop_acceleration;
  double worst = 0;
  ArmVector v = v0;
  for (int k = 0; k < 600; ++k) {
    sim.step();
    const ArmVector now = sim.arm().qd_desired;
    for (int i = 0; i < 7; ++i) worst = std::max(worst, std::abs(now[i] - v[i]) / sim.timestep());
    v = now;
  }
  EXPECT_LE(worst, a * (1 + 1e-9));
  EXPECT_LT(maxAbsError(sim.arm().qd_desired, ArmVector{}), 1e-12) << "at rest after 0.6 s";
  const double stop = sim.arm().q_desired[0] - q0[0];
  EXPECT_NEAR(stop, v0[0] * v0[0] / (2 * a), 0.01) << "braked along its way, v^2 / 2a on";
  EXPECT_LT(maxAbsError(sim.arm().q, sim.arm().q_desired), 2e-3);
  EXPECT_FALSE(sim.armCommanded()) << "holds once at rest";
}

TEST(Simulator, AScheduledTrajectoryHoldsTheArmUntilItsStart) {
  Simulator sim(projectScene(), kTestGl);
  const ArmVector before = sim.arm().q;
  ASSERT_TRUE(sim.followTrajectory(moveTo(kObserve, 3.0), sim.defaultTolerances(), 1.0, nullptr).ok());
  runFor(&sim, 0.9);
  EXPECT_LT(maxAbsError(sim.arm().q, before), 1e-3) << "moved before the start";
  EXPECT_EQ(sim.trajectoryStatus().state, TrajectoryStatus::State::kActive);
  EXPECT_EQ(runTrajectory(&sim, 6.0), TrajectoryStatus::State::kSucceeded) << sim.trajectoryStatus().message;
  EXPECT_GE(sim.time(), 4.0);
  EXPECT_LT(maxAbsError(sim.arm().q, kObserve), 3e-3);
}

TEST(Simulator, APerJointPathToleranceAbortsNamingTheJoint) {
  Simulator sim(projectScene(), kTestGl);
  TrackingTolerances tight = sim.defaultTolerances();
  tight.path_position[1] = 1e-5;  // the shoulder lags more than this on any fast move
  ASSERT_TRUE(sim.followTrajectory(moveTo(kObserve, 1.5), tight, 0.0, nullptr).ok());
  EXPECT_EQ(runTrajectory(&sim, 4.0), TrajectoryStatus::State::kAborted);
  EXPECT_EQ(sim.trajectoryStatus().code, TrajectoryError::kPathTolerance);
  EXPECT_NE(sim.trajectoryStatus().message.find("iiwa_joint_2"), std::string::npos)
      << sim.trajectoryStatus().message;
}

TEST(Simulator, RefusedTrajectoriesLeaveTheArmAsItWas) {
  Simulator sim(projectScene(), kTestGl);
  runFor(&sim, 0.2);
  const ArmVector before = sim.arm().q;
  JointTrajectory far = moveTo(kObserve, 0.0);
  EXPECT_EQ(sim.followTrajectory(far, nullptr).code, TrajectoryError::kStartTooFar);
  JointTrajectory nan = moveTo(kObserve, 2.0);
  nan.points[0].positions[1] = std::nan("");
  EXPECT_EQ(sim.followTrajectory(nan, nullptr).code, TrajectoryError::kInvalidGoal);
  EXPECT_EQ(sim.trajectoryStatus().state, TrajectoryStatus::State::kNone);
  runFor(&sim, 0.5);
  EXPECT_LT(maxAbsError(sim.arm().q, before), 1e-3);
}

TEST(Simulator, VelocityCommandsMoveTheArmAndTheWatchdogHoldsIt) {
  Simulator sim(projectScene(), kTestGl);
  ArmVector qd{};
  qd[0] = 0.5;
  EXPECT_FALSE(sim.commandJointVelocities(ArmVector{{5.0}}).ok()) << "beyond the A1 limit";
  for (int i = 0; i < 500; ++i) {  // 0.5 s of commands every 10 ms
    if (i % 10 == 0) {
      ASSERT_TRUE(sim.commandJointVelocities(qd).ok());
    }
    sim.step();
  }
  // 0.5 s at 0.5 rad/s less the 50 ms ramp up at 10 rad/s^2 (config/sim.yaml safety).
  const double moved = sim.arm().q[0];
  EXPECT_NEAR(moved, 0.25 - 0.0125, 0.01);
  runFor(&sim, 1.0);  // no more commands: after 100 ms the watchdog ramps down (50 ms) and holds
  EXPECT_NEAR(sim.arm().q[0], moved + 0.0455 + 0.0125, 0.01);
  EXPECT_EQ(sim.arm().qd_desired[0], 0.0);
}

TEST(Simulator, GrippingNothingClosesAndReportsNoObject) {
  Simulator sim(projectScene(), kTestGl);
  EXPECT_FALSE(sim.commandGripper(0.0, 300).ok()) << "300 N is beyond the 2F-85";
  EXPECT_FALSE(sim.commandGripper(0.2, 100).ok()) << "0.2 m is beyond the stroke";
  ASSERT_TRUE(sim.commandGripper(0.0, 50).ok());
  runFor(&sim, 1.5);
  const GripperStatus g = sim.gripper();
  EXPECT_LT(g.width, 0.002);
  EXPECT_TRUE(g.settled);
  EXPECT_FALSE(g.holding);
}

namespace {

// Spawns a cube on the table, grasps it from above and lifts it back to 15 cm above
// where it was; returns that pose (the arm's).
ArmVector graspAndLift(Simulator* sim, const Eigen::Vector3d& cube) {
  EXPECT_TRUE(sim->spawnCubes({CubePose{"", cube, Eigen::Quaterniond::Identity()}}).ok());
  const ArmVector pre =
      toolDownIk(sim->model(), cube + Eigen::Vector3d(0, 0, 0.15), Eigen::Vector3d::UnitX(), kObserve);
  // The pads reach 20 mm below the tool point and the gripper body 20 mm above it: grasp
  // 10 mm above the cube's centre so the body clears the cube's top.
  const ArmVector grasp =
      toolDownIk(sim->model(), cube + Eigen::Vector3d(0, 0, 0.01), Eigen::Vector3d::UnitX(), pre);
  EXPECT_TRUE(sim->followTrajectory(moveTo(pre, 3.0), nullptr).ok());
  EXPECT_EQ(runTrajectory(sim, 5.0), TrajectoryStatus::State::kSucceeded) << sim->trajectoryStatus().message;
  EXPECT_TRUE(sim->followTrajectory(moveTo(grasp, 1.5), nullptr).ok());
  EXPECT_EQ(runTrajectory(sim, 3.0), TrajectoryStatus::State::kSucceeded) << sim->trajectoryStatus().message;
  EXPECT_TRUE(sim->commandGripper(0.0, 100).ok());
  runFor(sim, 1.0);
  const GripperStatus g = sim->gripper();
  EXPECT_TRUE(g.holding);
  EXPECT_NEAR(g.width, 0.05, 0.002);
  EXPECT_TRUE(sim->followTrajectory(moveTo(pre, 1.0), nullptr).ok());
  EXPECT_EQ(runTrajectory(sim, 3.0), TrajectoryStatus::State::kSucceeded) << sim->trajectoryStatus().message;
  return pre;
}

}  // namespace

// A grasp and lift touches the scene only through the fingers on the cube and the cube on
// the table; the fingers driven into the table top are counted, with the bodies named.
TEST(Simulator, TheRobotTouchingTheSceneIsCountedAGraspIsNot) {
  Simulator sim(projectScene(), kTestGl);
  const double z = sim.scene().scene.spawn_regions.at("table").z;
  const ArmVector pre = graspAndLift(&sim, Eigen::Vector3d(0.55, 0.0, z));
  ASSERT_FALSE(HasFailure());
  EXPECT_EQ(sim.sceneContacts().count(), 0) << sim.sceneContacts().last();
  ASSERT_TRUE(sim.commandGripper(vpp_world::kGripperStroke, 100).ok());
  runFor(&sim, 1.0);
  // The tool point 3 cm below the table top 15 cm to the side: the pads (20 mm below it) hit.
  const ArmVector down = toolDownIk(sim.model(), Eigen::Vector3d(0.55, 0.15, z - 0.025 - 0.03 + 0.02),
                                    Eigen::Vector3d::UnitX(), pre);
  ASSERT_TRUE(sim.followTrajectory(moveTo(down, 2.0), nullptr).ok());
  runTrajectory(&sim, 4.0);
  EXPECT_GE(sim.sceneContacts().count(), 1);
  EXPECT_NE(sim.sceneContacts().last().find("gripper_finger"), std::string::npos)
      << sim.sceneContacts().last();
}

TEST(Simulator, FingersClosedOnACubeOpenFromWhereTheyStopped) {
  Simulator sim(projectScene(), kTestGl);
  const double z = sim.scene().scene.spawn_regions.at("table").z;
  graspAndLift(&sim, Eigen::Vector3d(0.55, 0.0, z));
  ASSERT_FALSE(HasFailure());
  const double held = sim.gripper().width;
  ASSERT_TRUE(sim.commandGripper(held + 0.01, 100).ok());
  // 10 mm at the gripper's speed, then the 30 ms still that ends a move: not the way back
  // from the setpoint the close left inside the cube (40 mm more).
  const double expected = 0.01 / sim.scene().sim.controller.gripper_speed + 0.03;
  double t = 0;
  for (sim.step(), t += sim.timestep(); !sim.gripper().settled && t < 2; sim.step()) t += sim.timestep();
  RecordProperty("reopen_s", std::to_string(t));
  EXPECT_LT(t, expected + 0.05) << "10 mm took " << t << " s";
  EXPECT_NEAR(sim.gripper().width, held + 0.01, 0.002);
  EXPECT_FALSE(sim.gripper().holding);
}

namespace {

// The tool straight down at `grasp`, its x along `tool_x`, by way of 25 cm above it; returns
// the joints there above.
ArmVector toolDownTo(Simulator* sim, const Eigen::Vector3d& grasp, const Eigen::Vector3d& tool_x) {
  const ArmVector pre = toolDownIk(sim->model(), grasp + Eigen::Vector3d(0, 0, 0.25), tool_x, kObserve);
  const ArmVector down = toolDownIk(sim->model(), grasp, tool_x, pre);
  EXPECT_TRUE(sim->followTrajectory(moveTo(pre, 3.0), nullptr).ok());
  EXPECT_EQ(runTrajectory(sim, 5.0), TrajectoryStatus::State::kSucceeded) << sim->trajectoryStatus().message;
  EXPECT_TRUE(sim->followTrajectory(moveTo(down, 1.5), nullptr).ok());
  EXPECT_EQ(runTrajectory(sim, 3.0), TrajectoryStatus::State::kSucceeded) << sim->trajectoryStatus().message;
  return pre;
}

}  // namespace

// An L-bracket leaning on its legs' ends (its tilted rest), closed on across its 30 mm
// width as a bench trial did: it chatters between the fingers, whose gap holds all the
// same, and the gripper reports it held.
TEST(Simulator, FingersClosedOnALeaningBracketSettleHoldingIt) {
  SceneInputs scene = projectScene();
  Simulator sim(scene, kTestGl);
  const double surface = scene.scene.spawn_regions.at("table").z - 0.5 * scene.cube.edge;
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.4280, -0.0046, 0.7070, -0.5630).normalized();
  const Eigen::Vector3d p(0.4340, -0.0784, surface + 0.0074);
  ASSERT_TRUE(sim.spawnCubes({CubePose{"", p, q}}, 0, 0, {"l_bracket"}).ok());
  const Eigen::Vector3d grasp(0.4238, -0.0863, surface + 0.0241), tool_x(-0.793, -0.610, 0);
  toolDownTo(&sim, grasp, tool_x);
  ASSERT_FALSE(HasFailure());
  ASSERT_TRUE(sim.commandGripper(0.0, 100).ok());
  double t = 0;
  for (sim.step(); !sim.gripper().settled && t < 2; sim.step()) t += sim.timestep();
  const GripperStatus g = sim.gripper();
  EXPECT_TRUE(g.settled) << "the fingers still moving after 2 s, " << g.width * 1e3 << " mm apart";
  EXPECT_TRUE(g.holding);
  EXPECT_NEAR(g.width, 0.030, 0.002);
}

TEST(Simulator, AGraspedCubeStaysWithin2mmOfTheFingersThroughAFullSpeedMove) {
  Simulator sim(projectScene(), kTestGl);
  const double z = sim.scene().scene.spawn_regions.at("table").z;
  const ArmVector pre = graspAndLift(&sim, Eigen::Vector3d(0.55, 0.0, z));
  ASSERT_FALSE(HasFailure());

  // Full speed on A1 and A4: accelerate in 0.2 s to the velocity limit, cruise 0.6 s,
  // stop in 0.2 s.
  JointTrajectory fast;
  fast.joint_names = vpp_world::armJointNames();
  const double v1 = sim.armLimits()[0].velocity, v4 = sim.armLimits()[3].velocity;
  const double fractions[] = {0.1, 0.7, 0.8};
  const double times[] = {0.2, 0.8, 1.0};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> q(pre.begin(), pre.end()), qd(7, 0.0);
    q[0] += fractions[k] * v1;
    q[3] += fractions[k] * v4;
    if (k < 2) {
      qd[0] = v1;
      qd[3] = v4;
    }
    fast.points.push_back(TrajectoryPoint{q, qd, times[k]});
  }
  const int tool = bodyId(sim.model(), "tool");
  const int cube_body = bodyId(sim.model(), cubeBodyName(0));
  auto cubeInTool = [&]() {
    return Eigen::Vector3d(bodyPose(sim.model(), sim.data(), tool).inverse() *
                           bodyPose(sim.model(), sim.data(), cube_body).translation());
  };
  const Eigen::Vector3d start = cubeInTool();
  ASSERT_TRUE(sim.followTrajectory(fast, nullptr).ok());
  double worst = 0, peak_speed = 0;
  int not_holding = 0;
  for (int i = 0; i < 1500; ++i) {
    sim.step();
    worst = std::max(worst, (cubeInTool() - start).norm());
    if (!sim.gripper().holding) ++not_holding;
    peak_speed = std::max(peak_speed, std::abs(sim.arm().qd[0]));
  }
  EXPECT_EQ(sim.trajectoryStatus().state, TrajectoryStatus::State::kSucceeded)
      << sim.trajectoryStatus().message;
  EXPECT_GT(peak_speed, 0.95 * v1) << "the move reached full speed";
  RecordProperty("cube_slip_mm", std::to_string(worst * 1e3));
  EXPECT_LT(worst, 0.002) << "the cube moved " << worst * 1e3 << " mm relative to the fingers";
  EXPECT_EQ(not_holding, 0) << "the gripper said it held nothing in " << not_holding << " steps of the move";
  EXPECT_TRUE(sim.gripper().holding);
}

// A tee standing on its pipe's end, held by the pipe 13 mm below its top: a cylinder meets
// each flat pad at one point, and the part must not creep through the lift and a full-speed move.
TEST(Simulator, AHeldTeeStaysWithin1mmOfTheFingersThroughALiftAndAFullSpeedMove) {
  SceneInputs scene = projectScene();
  Simulator sim(scene, kTestGl);
  const double surface = scene.scene.spawn_regions.at("table").z - 0.5 * scene.cube.edge;
  const vpp_world::PartSpec* tee = scene.parts.find("t_fitting");
  ASSERT_NE(tee, nullptr);
  const auto standing = std::find_if(tee->resting_faces.begin(), tee->resting_faces.end(),
                                     [](const auto& f) { return f.normal.x() > 0.99; });
  ASSERT_NE(standing, tee->resting_faces.end());
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * standing->orientation();
  const Eigen::Vector3d p(0.55, 0.0, surface + standing->origin_height + 0.0005);
  ASSERT_TRUE(sim.spawnCubes({CubePose{"", p, q}}, 0, 0, {"t_fitting"}).ok());
  runFor(&sim, 0.5);
  const Eigen::Vector3d grasp = p + q * Eigen::Vector3d(-0.027, 0, 0);
  const Eigen::Vector3d across = q * Eigen::Vector3d::UnitY(), tool_x(-across.y(), across.x(), 0);
  const ArmVector pre = toolDownTo(&sim, grasp, tool_x);
  ASSERT_FALSE(HasFailure());
  ASSERT_TRUE(sim.commandGripper(0.0, 100).ok());
  runFor(&sim, 0.5);
  ASSERT_TRUE(sim.gripper().holding) << "the fingers " << sim.gripper().width * 1e3 << " mm apart";
  const int tool = bodyId(sim.model(), "tool");
  const int body = bodyId(sim.model(), "t_fitting_0");
  auto partInTool = [&]() {
    return Eigen::Vector3d(bodyPose(sim.model(), sim.data(), tool).inverse() *
                           bodyPose(sim.model(), sim.data(), body).translation());
  };
  const Eigen::Vector3d start = partInTool();
  double worst = 0;
  // Up 25 cm in 0.6 s (clear of the shelf), then A1 at its velocity limit for 0.6 s and to rest.
  ASSERT_TRUE(sim.followTrajectory(moveTo(pre, 0.6), nullptr).ok());
  for (int i = 0; i < 800; ++i) sim.step(), worst = std::max(worst, (partInTool() - start).norm());
  JointTrajectory fast;
  fast.joint_names = vpp_world::armJointNames();
  const double v1 = sim.armLimits()[0].velocity;
  const double fractions[] = {0.1, 0.7, 0.8}, times[] = {0.2, 0.8, 1.0};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> qk(pre.begin(), pre.end()), qd(7, 0.0);
    qk[0] += fractions[k] * v1;
    if (k < 2) qd[0] = v1;
    fast.points.push_back(TrajectoryPoint{qk, qd, times[k]});
  }
  ASSERT_TRUE(sim.followTrajectory(fast, nullptr).ok());
  for (int i = 0; i < 1500; ++i) sim.step(), worst = std::max(worst, (partInTool() - start).norm());
  EXPECT_EQ(sim.trajectoryStatus().state, TrajectoryStatus::State::kSucceeded)
      << sim.trajectoryStatus().message;
  RecordProperty("tee_slip_mm", std::to_string(worst * 1e3));
  EXPECT_LT(worst, 0.001) << "the tee moved " << worst * 1e3 << " mm relative to the fingers";
  EXPECT_TRUE(sim.gripper().holding);
}

TEST(Simulator, ResetAndARepeatedSeedReproduceStatesBitForBit) {
  Simulator sim(projectScene(), kTestGl);
  const std::vector<double> initial = physicalState(sim);
  auto run = [&]() {
    std::vector<CubePose> placed;
    EXPECT_TRUE(sim.spawnRandomCubes("table", 3, 7, true, 0, &placed).ok());
    EXPECT_EQ(placed.size(), 3u);
    EXPECT_TRUE(sim.followTrajectory(moveTo(kObserve, 1.0), nullptr).ok());
    EXPECT_TRUE(sim.commandGripper(0.03, 80).ok());
    runFor(&sim, 1.5);
    return physicalState(sim);
  };
  const std::vector<double> first = run();
  sim.reset();
  EXPECT_EQ(firstDifference(physicalState(sim), initial), "") << "reset returns to the initial state exactly";
  const std::vector<double> second = run();
  EXPECT_EQ(firstDifference(first, second), "") << "the same seed and commands give the same states";
  EXPECT_GT(sim.time(), 2.9) << "the clock is not rewound by reset";
}

TEST(Simulator, RandomSpawnsStayInTheirRegionApartAndRefuseNonsense) {
  Simulator sim(projectScene(), kTestGl);
  std::vector<CubePose> placed;
  const int pool = sim.scene().scene.cube_pool;
  ASSERT_TRUE(sim.spawnRandomCubes("table", pool, 3, true, 0.1, &placed).ok());
  const auto& r = sim.scene().scene.spawn_regions.at("table");
  for (size_t i = 0; i < placed.size(); ++i) {
    EXPECT_GE(placed[i].position.x(), r.x_min);
    EXPECT_LE(placed[i].position.x(), r.x_max);
    EXPECT_GE(placed[i].position.y(), r.y_min);
    EXPECT_LE(placed[i].position.y(), r.y_max);
    for (size_t j = 0; j < i; ++j) EXPECT_GE((placed[i].position - placed[j].position).norm(), 0.1);
  }
  EXPECT_EQ(static_cast<int>(sim.cubePoses().size()), pool);
  EXPECT_FALSE(sim.spawnRandomCubes("moon", 1, 1, false, 0, nullptr).ok());
  EXPECT_FALSE(sim.spawnRandomCubes("table", 99, 1, false, 0, nullptr).ok());
  EXPECT_FALSE(sim.spawnRandomCubes("table", pool, 1, false, 0.5, nullptr).ok()) << "cannot fit";
  EXPECT_FALSE(
      sim.spawnCubes({CubePose{"", Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Quaterniond::Identity()}})
          .ok());
  EXPECT_EQ(static_cast<int>(sim.cubePoses().size()), pool) << "a refused spawn changes nothing";
}

TEST(Simulator, TaggedCubesComeFromTheirOwnPoolSlots) {
  Simulator sim(projectScene(), kTestGl);
  const int marked = sim.scene().scene.cube_pool, tagged = sim.scene().tags.cube_count;
  ASSERT_GE(tagged, 2);
  std::vector<CubePose> placed;
  ASSERT_TRUE(sim.spawnRandomCubes("table", 3, 5, false, 0, &placed, 2).ok());
  ASSERT_EQ(placed.size(), 3u);
  // One marked cube in slot 0, then the first two tagged slots.
  EXPECT_EQ(placed[0].name, cubeBodyName(0));
  EXPECT_EQ(placed[1].name, cubeBodyName(marked));
  EXPECT_EQ(placed[2].name, cubeBodyName(marked + 1));
  const std::vector<CubePose> now = sim.cubePoses();
  ASSERT_EQ(now.size(), 3u);
  for (const CubePose& p : placed) {
    bool found = false;
    for (const CubePose& c : now)
      found = found || (c.name == p.name && (c.position - p.position).norm() < 1e-9);
    EXPECT_TRUE(found) << p.name;
  }
  // The same draws with or without tags: only the slots differ.
  std::vector<CubePose> plain;
  ASSERT_TRUE(sim.spawnRandomCubes("table", 3, 5, false, 0, &plain).ok());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR((plain[k].position - placed[k].position).norm(), 0, 1e-12);
  EXPECT_FALSE(sim.spawnCubes(std::vector<CubePose>(tagged + 1, placed[0]), tagged + 1).ok())
      << "more tagged cubes than the pool holds";
  EXPECT_FALSE(sim.spawnCubes({placed[0]}, 2).ok()) << "more tagged than cubes";
  EXPECT_FALSE(sim.spawnRandomCubes("table", marked + 1, 1, false, 0.01, nullptr).ok())
      << "more marked cubes than the pool holds";
  EXPECT_EQ(sim.cubePoses().size(), 3u) << "refused spawns change nothing";
}

// Tagged boxes come after the tagged cubes and rest on whichever face was drawn: their
// centre as high over the table as half their extent along the up axis, and still there
// after a second of physics.
TEST(Simulator, TaggedBoxesRestOnTheDrawnFaceAtTheirHeight) {
  Simulator sim(projectScene(), kTestGl);
  const auto& tags = sim.scene().tags;
  const int marked = sim.scene().scene.cube_pool;
  ASSERT_GE(tags.box_count, 2);
  const double table_top = sim.scene().scene.spawn_regions.at("table").z - sim.scene().cube.edge / 2;
  int heights_seen = 0;
  double last_height = 0;
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    std::vector<CubePose> placed;
    ASSERT_TRUE(sim.spawnRandomCubes("table", 4, seed, true, 0.1, &placed, 1, 2).ok());
    ASSERT_EQ(placed.size(), 4u);
    EXPECT_EQ(placed[1].name, cubeBodyName(marked));
    EXPECT_EQ(placed[2].name, cubeBodyName(marked + tags.cube_count));
    EXPECT_EQ(placed[3].name, cubeBodyName(marked + tags.cube_count + 1));
    runFor(&sim, 1.0);
    for (const CubePose& now : sim.cubePoses()) {
      if (now.name != placed[2].name && now.name != placed[3].name) continue;
      const Eigen::Vector3d up = now.orientation.conjugate() * Eigen::Vector3d::UnitZ();
      const double height = std::abs(up.dot(tags.box_size));
      EXPECT_NEAR(now.position.z(), table_top + height / 2, 1e-3) << now.name << ", seed " << seed;
      for (const CubePose& p : placed) {
        if (p.name == now.name) {
          EXPECT_LT((p.position - now.position).head<2>().norm(), 1e-3) << "it moved";
        }
      }
      heights_seen += std::abs(height - last_height) > 1e-6;
      last_height = height;
    }
  }
  EXPECT_GT(heights_seen, 2) << "the boxes lay on more than one kind of face";
  EXPECT_FALSE(sim.spawnRandomCubes("table", 3, 1, false, 0, nullptr, 0, tags.box_count + 1).ok())
      << "more boxes than the pool holds";
  EXPECT_FALSE(sim.spawnRandomCubes("table", 3, 1, false, 0, nullptr, 2, 2).ok()) << "more tagged than cubes";
}

// The pixel-centre convention of vpp_world/camera_model.h (and so of CameraInfo): the red
// dot on a cube's top face is found where the model projects its centre.
TEST(Simulator, TheCameraModelProjectsAKnownPointWithinHalfAPixel) {
  SceneInputs scene = projectScene();
  scene.sim.controller.initial_arm = kObserve;
  Simulator sim(scene, kTestGl);
  const vpp_world::PinholeIntrinsics k = sim.wristIntrinsics();
  EXPECT_NEAR(k.fx, 886.8100134752651, 1e-6);
  EXPECT_DOUBLE_EQ(k.cx, 511.5);
  const double z = sim.scene().scene.spawn_regions.at("table").z;
  const struct { double x, y, yaw; } spots[] = {{0.545, 0.0, 0.3}, {0.48, 0.1, -0.7}, {0.63, -0.12, 2.0}};
  for (const auto& s : spots) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()));
    ASSERT_TRUE(sim.spawnCubes({CubePose{"", Eigen::Vector3d(s.x, s.y, z), q}}).ok());
    runFor(&sim, 0.05);
    const CubePose cube = sim.cubePoses().at(0);
    const Eigen::Vector3d dot =
        cube.position + cube.orientation * vpp_world::dotCentre(sim.scene().cube, vpp_world::CubeFace::kPosZ);
    const Eigen::Vector2d expected = vpp_world::project(k, sim.wristCameraPose().inverse() * dot);
    RgbImage img;
    sim.renderWrist(&img);
    // Redness-weighted centroid in a disc that holds the dot (12 px) but not the border (20 px).
    double sw = 0, su = 0, sv = 0;
    const int r = 16;
    for (int v = static_cast<int>(expected.y()) - r; v <= static_cast<int>(expected.y()) + r; ++v) {
      for (int u = static_cast<int>(expected.x()) - r; u <= static_cast<int>(expected.x()) + r; ++u) {
        if (std::hypot(u - expected.x(), v - expected.y()) > r) continue;
        const uint8_t* p = img.pixel(u, v);
        const double w = std::max(0.0, (p[0] - static_cast<double>(p[2])) / 255.0);
        sw += w;
        su += w * u;
        sv += w * v;
      }
    }
    ASSERT_GT(sw, 50) << "no red dot near " << expected.transpose();
    const Eigen::Vector2d seen(su / sw, sv / sw);
    EXPECT_LT((seen - expected).norm(), 0.5)
        << "seen " << seen.transpose() << " expected " << expected.transpose();
  }
}

TEST(Simulator, TheRenderedDepthIsTheOpticalZOfTheTableAndOfACubesTopWithinAMillimetre) {
  SceneInputs scene = projectScene();
  scene.sim.controller.initial_arm = kObserve;
  Simulator sim(scene, kTestGl);
  const vpp_world::PinholeIntrinsics k = sim.wristIntrinsics();
  const double z = sim.scene().scene.spawn_regions.at("table").z;
  const double half = 0.5 * sim.scene().cube.edge;
  const Eigen::Vector3d centre(0.60, -0.08, z);
  ASSERT_TRUE(sim.spawnCubes({CubePose{"", centre,
                                       Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))}})
                  .ok());
  runFor(&sim, 0.05);
  const Eigen::Isometry3d camera_T_world = sim.wristCameraPose().inverse();
  RgbImage img;
  DepthImage depth;
  sim.renderWrist(&img, &depth);
  ASSERT_EQ(depth.width, k.width);
  ASSERT_EQ(depth.height, k.height);
  // Points of the cube's top and of the table top (the cube's bottom face's plane), each at
  // the pixel it projects to.
  const Eigen::Vector3d top = sim.cubePoses().at(0).position + Eigen::Vector3d(0, 0, half);
  const Eigen::Vector3d table(0.50, 0.10, z - half);
  for (const Eigen::Vector3d& p : {top, table}) {
    const Eigen::Vector3d c = camera_T_world * p;
    const Eigen::Vector2d uv = vpp_world::project(k, c);
    const float d = depth.at(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
    EXPECT_NEAR(d, c.z(), 1e-3) << "at " << p.transpose();
  }
}

// Every part and unknown object on every kind of its resting faces, at three yaws, stays
// where it was put: within 1 mm and 1 deg after a second (a cylinder on its side may roll:
// only its axis' direction and height are held to that).
TEST(Simulator, EveryPartRestsOnEachKindOfItsRestingFacesWhereItWasPut) {
  SceneInputs scene = projectScene();
  Simulator sim(scene, kTestGl);
  const double surface = scene.scene.spawn_regions.at("table").z - 0.5 * scene.cube.edge;
  ASSERT_FALSE(scene.parts.parts.empty());
  ASSERT_FALSE(scene.parts.unknown_objects.empty());
  for (int kind = 0; kind < scene.parts.pooledKinds(); ++kind) {
    const vpp_world::PartSpec& part = scene.parts.pooled(kind);
    std::vector<int> seen_kind;
    for (const auto& face : part.resting_faces) {
      if (std::find(seen_kind.begin(), seen_kind.end(), face.kind) != seen_kind.end()) continue;
      seen_kind.push_back(face.kind);
      for (const double yaw : {0.0, 1.1, -2.3}) {
        const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * face.orientation();
        const Eigen::Vector3d p(0.55, 0.0, surface + face.origin_height + 0.0005);
        ASSERT_TRUE(sim.spawnCubes({CubePose{"", p, q}}, 0, 0, {part.name}).ok());
        runFor(&sim, 1.0);
        const auto poses = sim.cubePoses();
        ASSERT_EQ(poses.size(), 1u);
        EXPECT_EQ(poses[0].name, part.name + "_0");
        const std::string where =
            part.name + " on face " + std::to_string(face.kind) + " yaw " + std::to_string(yaw);
        EXPECT_NEAR(poses[0].position.z(), surface + face.origin_height, 1e-3) << where;
        const Eigen::Vector3d down = poses[0].orientation * face.normal;
        EXPECT_LT(std::acos(std::min(1.0, -down.z())), 1.0 * M_PI / 180) << where << ": the face still down";
        EXPECT_LT((poses[0].position - p).head<2>().norm(), 1e-3) << where;
        // Nor does it turn or roll where it rests (a part touching the table at one point a step
        // spun; a cylinder on its side with no rolling friction rolled away).
        EXPECT_LT(Eigen::AngleAxisd(poses[0].orientation * q.inverse()).angle(), 1.0 * M_PI / 180) << where;
      }
    }
  }
}

// A cylinder on its side rests, as a real one would: MuJoCo's soft contacts let it creep at
// a little rolling friction, and over a scene's minute that reads as a neighbour disturbed.
TEST(Simulator, ACylinderOnItsSideStaysWithinAMillimetreOverTwentySeconds) {
  SceneInputs scene = projectScene();
  Simulator sim(scene, kTestGl);
  const double surface = scene.scene.spawn_regions.at("table").z - 0.5 * scene.cube.edge;
  const vpp_world::PartSpec* cylinder = scene.parts.find("cylinder");
  ASSERT_NE(cylinder, nullptr);
  const auto side =
      std::find_if(cylinder->resting_faces.begin(), cylinder->resting_faces.end(),
                   [](const vpp_world::RestingFace& f) { return std::abs(f.normal.z()) < 1e-6; });
  ASSERT_NE(side, cylinder->resting_faces.end());
  std::vector<CubePose> at;
  for (const double yaw : {0.3, 1.9}) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * side->orientation();
    // Let go half a millimetre up, as a put-down does.
    const Eigen::Vector3d p(0.45 + 0.15 * at.size(), at.empty() ? -0.1 : 0.1,
                            surface + side->origin_height + 5e-4);
    at.push_back(CubePose{"", p, q});
  }
  ASSERT_TRUE(sim.spawnCubes(at, 0, 0, {"cylinder", "cylinder"}).ok());
  runFor(&sim, 1.0);
  const auto settled = sim.cubePoses();
  runFor(&sim, 20.0);
  const auto later = sim.cubePoses();
  ASSERT_EQ(later.size(), 2u);
  for (size_t k = 0; k < later.size(); ++k) {
    const double crept = (later[k].position - settled[k].position).norm();
    std::printf("%s crept %.2f mm\n", later[k].name.c_str(), crept * 1e3);
    EXPECT_LT(crept, 1e-3) << later[k].name;
  }
}

TEST(Simulator, PartsBeyondThePoolOrOfNoKindAreRefusedAndUnknownObjectsSpawned) {
  Simulator sim(projectScene(), kTestGl);
  const CubePose at{"", Eigen::Vector3d(0.5, 0, 0.2), Eigen::Quaterniond::Identity()};
  EXPECT_FALSE(sim.spawnCubes({at, at, at}, 0, 0, {"cylinder", "cylinder", "cylinder"}).ok());
  const Verdict v = sim.spawnCubes({at}, 0, 0, {"sphere"});
  EXPECT_FALSE(v.ok());
  EXPECT_NE(v.message.find("no part or unknown object 'sphere'"), std::string::npos) << v.message;
  std::vector<CubePose> placed;
  ASSERT_TRUE(
      sim.spawnRandomCubes("table", 5, 3, true, 0, &placed, 0, 0, {"t_fitting", "l_bracket", "wedge"}).ok());
  ASSERT_EQ(placed.size(), 5u);
  EXPECT_EQ(placed[2].name, "t_fitting_0");
  EXPECT_EQ(placed[3].name, "l_bracket_0");
  EXPECT_EQ(placed[4].name, "wedge_0");  // an unknown object, pooled as a part
  EXPECT_EQ(placed[0].name, cubeBodyName(0));
}

// MuJoCo 2.2's box-box collision returned deep spurious contacts that threw 19 of 100
// spawned cubes off the table (mjcf_builder.h): every spawned cube must rest where put.
TEST(Simulator, RandomlySpawnedCubesRestWhereTheyWerePut) {
  Simulator sim(projectScene(), kTestGl);
  const int trials = 60;
  int moved = 0;
  for (int seed = 0; seed < trials; ++seed) {
    std::vector<CubePose> placed;
    ASSERT_TRUE(sim.spawnRandomCubes("table", 1, seed, seed % 2 == 1, 0, &placed).ok());
    runFor(&sim, 1.0);
    const CubePose now = sim.cubePoses().at(0);
    const double d = (now.position - placed[0].position).norm();
    const double a = now.orientation.angularDistance(placed[0].orientation);
    if (d > 0.002 || a > 0.02) {
      ++moved;
      std::printf("seed %d (face %s): moved %.1f mm, %.1f deg\n", seed, seed % 2 ? "random" : "top", d * 1e3,
                  a * 180 / M_PI);
    }
  }
  RecordProperty("moved", moved);
  EXPECT_EQ(moved, 0) << moved << " of " << trials << " spawned cubes did not stay";
}

// Safety limits in the command path (config/sim.yaml safety), before the physics.
TEST(Simulator, VelocityCommandsAreSlewedAtTheAccelerationLimit) {
  SceneInputs scene = projectScene();
  scene.sim.controller.velocity_timeout = 1.0;  // one command, no watchdog within the test
  Simulator sim(scene, kTestGl);
  ArmVector qd{};
  qd[6] = 1.0;
  ASSERT_TRUE(sim.commandJointVelocities(qd).ok());
  runFor(&sim, 0.02);
  EXPECT_NEAR(sim.arm().qd_desired[6], 10.0 * 0.02, 1e-9) << "20 ms at 10 rad/s^2";
  runFor(&sim, 0.1);
  EXPECT_DOUBLE_EQ(sim.arm().qd_desired[6], 1.0) << "at the command after 100 ms";
}

TEST(Simulator, ATrajectoryAcceleratingBeyondTheLimitIsRefused) {
  Simulator sim(projectScene(), kTestGl);
  JointTrajectory fast = moveTo(ArmVector{{0.04}}, 0.1);
  fast.points[0].velocities.assign(7, 0.0);  // a rest-to-rest cubic: 24 rad/s^2 at its ends
  const Verdict v = sim.followTrajectory(fast, nullptr);
  EXPECT_EQ(v.code, TrajectoryError::kLimitViolation);
  EXPECT_NE(v.message.find("accelerate"), std::string::npos) << v.message;
  JointTrajectory slow = moveTo(ArmVector{{0.04}}, 0.2);  // 6 rad/s^2
  slow.points[0].velocities.assign(7, 0.0);
  EXPECT_TRUE(sim.followTrajectory(slow, nullptr).ok());
}

TEST(Simulator, TheWorkspaceBoxRefusesTrajectoriesAndStopsVelocityCommandsAtItsWalls) {
  {
    Simulator sim(projectScene(), kTestGl);
    // Leaning A2 to 2 rad puts the tool about 8 cm below the floor.
    const Verdict v = sim.followTrajectory(moveTo(ArmVector{{0, 2.0}}, 5.0), nullptr);
    EXPECT_EQ(v.code, TrajectoryError::kLimitViolation);
    EXPECT_NE(v.message.find("outside the workspace box"), std::string::npos) << v.message;
    EXPECT_EQ(sim.trajectoryStatus().state, TrajectoryStatus::State::kNone);
  }
  SceneInputs scene = projectScene();
  scene.sim.safety.workspace_max.x() = 0.05;   // a wall 5 cm in front of the upright arm
  scene.sim.controller.velocity_timeout = 10;  // one command keeps driving: only the wall stops it
  Simulator sim(scene, kTestGl);
  ArmVector lean{};
  lean[1] = 0.5;  // A2 forward: the tool's x grows about 1.07 m per rad
  ASSERT_TRUE(sim.commandJointVelocities(lean).ok());
  runFor(&sim, 1.0);
  EXPECT_EQ(sim.safetyStops(), 1);
  EXPECT_NE(sim.lastSafetyStop().find("outside the workspace box"), std::string::npos)
      << sim.lastSafetyStop();
  EXPECT_LT(sim.arm().q[1], 0.06) << "stopped near 0.047 rad, not driven on to 0.5";
  EXPECT_TRUE(sim.insideWorkspace(sim.arm().q_desired));
  const Verdict on = sim.commandJointVelocities(lean);
  EXPECT_EQ(on.code, TrajectoryError::kLimitViolation) << "a command heading further out is refused";
  lean[1] = -0.5;
  EXPECT_TRUE(sim.commandJointVelocities(lean).ok()) << "and one heading back accepted";
}

TEST(Simulator, AHeldCubeToldToSlipFallsToTheTableAndTheFingersCloseOnNothing) {
  Simulator sim(projectScene(), kTestGl);
  EXPECT_FALSE(sim.dropHeldCube().ok()) << "nothing between the open fingers";
  const double z = sim.scene().scene.spawn_regions.at("table").z;
  const Eigen::Vector3d cube(0.55, 0.05, z);
  const ArmVector pre = graspAndLift(&sim, cube);
  ASSERT_FALSE(HasFailure());
  // Lowered to 3 cm over the table it has no room to slip out of the pads: refused, held.
  const ArmVector low =
      toolDownIk(sim.model(), cube + Eigen::Vector3d(0, 0, 0.04), Eigen::Vector3d::UnitX(), pre);
  ASSERT_TRUE(sim.followTrajectory(moveTo(low, 1.0), nullptr).ok());
  ASSERT_EQ(runTrajectory(&sim, 3.0), TrajectoryStatus::State::kSucceeded);
  const Verdict refused = sim.dropHeldCube();
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.message.find("no room below the held cube"), std::string::npos) << refused.message;
  EXPECT_TRUE(sim.gripper().holding);
  ASSERT_TRUE(sim.followTrajectory(moveTo(pre, 1.0), nullptr).ok());
  ASSERT_EQ(runTrajectory(&sim, 3.0), TrajectoryStatus::State::kSucceeded);
  EXPECT_NEAR(sim.gripper().speed, 0.0, 0.002) << "fingers blocked by the cube are still";
  ASSERT_TRUE(sim.dropHeldCube().ok());
  runFor(&sim, 0.02);
  EXPECT_LT(sim.gripper().speed, -0.01) << "the fingers close on after the cube is gone";
  runFor(&sim, 1.5);
  EXPECT_NEAR(sim.gripper().speed, 0.0, 0.002);
  EXPECT_FALSE(sim.gripper().holding) << "the fingers closed on nothing";
  EXPECT_LT(sim.gripper().width, 0.005);
  const auto cubes = sim.cubePoses();
  ASSERT_EQ(cubes.size(), 1u);
  EXPECT_NEAR(cubes[0].position.z(), z, 0.003) << "the cube fell back onto the table";
  EXPECT_LT((cubes[0].position - cube).head<2>().norm(), 0.03);
  EXPECT_FALSE(sim.dropHeldCube().ok()) << "nothing left to drop";
}

// An edge under the cube's last millimetre, which rays from its centre and near its corners
// missed: put 2.5 cm down into the table, the cube would be buried or flung out.
TEST(Simulator, AHeldCubeIsNotToldToSlipIntoAnEdgeUnderItsLastMillimetre) {
  Simulator sim(projectScene(), kTestGl);
  const double z = sim.scene().scene.spawn_regions.at("table").z;
  const ArmVector pre = graspAndLift(&sim, Eigen::Vector3d(0.55, 0.05, z));
  ASSERT_FALSE(HasFailure());
  // The table top ends at y = -0.35 and 15 cm up: its edge 1 mm inside the cube's side,
  // the cube's bottom 3 cm above it, so 5.5 cm down it would be 2.5 cm inside the table.
  const double edge = sim.scene().cube.edge;
  const Eigen::Vector3d over(0.55, -0.35 - (0.5 * edge - 0.001), 0.15 + 0.5 * edge + 0.03);
  // The cube sits a few millimetres off the tool point: moved twice, the second time by that.
  ArmVector q = pre;
  Eigen::Vector3d held = over - Eigen::Vector3d(0, 0, 0.01);
  for (int pass = 0; pass < 2; ++pass) {
    q = toolDownIk(sim.model(), over + (over - held) + Eigen::Vector3d(0, 0, 0.01), -Eigen::Vector3d::UnitY(),
                   q);
    const Verdict moved = sim.followTrajectory(moveTo(q, 2.0), nullptr);
    ASSERT_TRUE(moved.ok()) << moved.message;
    ASSERT_EQ(runTrajectory(&sim, 4.0), TrajectoryStatus::State::kSucceeded);
    runFor(&sim, 0.3);
    held =
        sim.cubePoses().at(0).position + (pass == 0 ? Eigen::Vector3d(0, 0, -0.01) : Eigen::Vector3d::Zero());
  }
  ASSERT_LT((held - over).norm(), 0.0005);
  const Verdict v = sim.dropHeldCube();
  EXPECT_FALSE(v.ok());
  EXPECT_NE(v.message.find("no room below the held cube to slip out (30 mm above table)"), std::string::npos)
      << v.message;
  EXPECT_LT((sim.cubePoses().at(0).position - held).norm(), 1e-9) << "put back where it was";
  runFor(&sim, 0.3);
  EXPECT_TRUE(sim.gripper().holding);
  // 10 cm further out, over the floor, it slips out.
  const ArmVector out =
      toolDownIk(sim.model(), over + Eigen::Vector3d(0, -0.1, 0.01), -Eigen::Vector3d::UnitY(), q);
  ASSERT_TRUE(sim.followTrajectory(moveTo(out, 2.0), nullptr).ok());
  ASSERT_EQ(runTrajectory(&sim, 4.0), TrajectoryStatus::State::kSucceeded);
  const Verdict slipped = sim.dropHeldCube();
  EXPECT_TRUE(slipped.ok()) << slipped.message;
  EXPECT_NE(slipped.message.find("the tool 0 deg from straight down, moving at 0.0"), std::string::npos)
      << slipped.message;
  runFor(&sim, 1.0);
  EXPECT_LT(sim.cubePoses().at(0).position.z(), 0.03) << "on the floor";
}

// A cube turned 45 deg about x falls with a face onto the table's edge, its corners beside
// the edge: the edge capsules at its ends stop it there, where with the corner spheres alone
// the table's edge went some 12 mm into it.
TEST(Simulator, ACubeFallingFaceOnOntoTheTablesEdgeDoesNotSinkThroughIt) {
  Simulator sim(projectScene(), kTestGl);
  const double half = 0.5 * sim.scene().cube.edge;
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()));
  // Centre 15 mm beyond the edge (y = -0.35, top at z = 0.15); the lower face 2 mm above it.
  const Eigen::Vector3d start(0.55, -0.365, 0.15 + (std::sqrt(2.0) * half - 0.015) + 0.002);
  ASSERT_TRUE(sim.spawnCubes({CubePose{"", start, turned}}).ok());
  double deepest = 0;  // how far the table's edge is inside the cube, at its worst
  for (int k = 0; k < 1500; ++k) {
    sim.step();
    const CubePose c = sim.cubePoses().at(0);
    for (double z : {0.13, 0.14, 0.15}) {
      const Eigen::Vector3d p =
          c.orientation.conjugate() * (Eigen::Vector3d(c.position.x(), -0.35, z) - c.position);
      deepest = std::max(deepest, half - p.cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(deepest, 0.002) << "the table's edge went " << deepest * 1e3 << " mm into the cube";
}

TEST(Simulator, AMountErrorMovesOnlyTheRenderedCameraByItsTransform) {
  vpp_sim::SceneInputs scene = vpp_sim_test::projectScene();
  scene.sim.camera_mount_error = vpp_sim::parseCameraMountError("3 -3 2.65 1.2 -1.2 1");
  vpp_sim::Simulator sim(scene, vpp_sim_test::kTestGl);
  const int optical = vpp_sim::bodyId(sim.model(), "camera_optical");
  // The URDF's camera_optical body stays where the URDF puts it; the camera is moved in it.
  const Eigen::Isometry3d nominal = vpp_sim::bodyPose(sim.model(), sim.data(), optical);
  const Eigen::Isometry3d want = nominal * scene.sim.camera_mount_error.transform();
  const Eigen::Isometry3d got = sim.wristCameraPose();
  EXPECT_LT((got.translation() - want.translation()).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(got.linear().transpose() * want.linear()).angle(), 1e-9);
  EXPECT_NEAR((got.translation() - nominal.translation()).norm(), 0.005, 0.0001);
}

TEST(Simulator, AMountErrorThatIsNotSixSaneNumbersIsRefused) {
  for (const char* bad :
       {"", "1 2 3", "1 2 3 4 5 6 7", "1 2 nan 0 0 0", "60 0 0 0 0 0", "0 0 0 0 25 0", "a b c d e f"}) {
    EXPECT_THROW(vpp_sim::parseCameraMountError(bad), std::invalid_argument) << "'" << bad << "'";
  }
  EXPECT_TRUE(vpp_sim::parseCameraMountError("0 0 0 0 0 0").zero());
}
