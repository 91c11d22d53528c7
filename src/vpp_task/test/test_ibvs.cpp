#include <gtest/gtest.h>

#include <random>

#include "vpp_task/grasp.h"
#include "vpp_task/ibvs.h"
#include "vpp_task/sequence.h"
#include "vpp_task/servo_loop.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/task_config.h"

namespace {

const vpp_motion::ArmVector kObserve = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;

// A closed loop of pure geometry: the camera where FK puts it, the face's corners
// projected by the pinhole model, the controller's twist turned into joint velocities and
// integrated. What the simulator adds (rendering, detection, tracking) is left out.
struct Loop : ::testing::Test {
  vpp_motion::Kinematics camera_kin{VPP_URDF, "camera_optical"};
  vpp_motion::Kinematics tool_kin{VPP_URDF, "tool"};
  vpp_world::CubeSpec cube = vpp_world::loadCubeSpec(std::string(VPP_CONFIG_DIR) + "/cube.yaml");
  vpp_world::PinholeIntrinsics camera = vpp_world::intrinsicsFromFovy(60, 1024, 1024);
  std::array<Eigen::Vector3d, 4> points = vpp_world::blueCornersInFaceFrame(cube);

  // The face frame in world: the top face of a cube on the table at (x, y), turned by yaw.
  Eigen::Isometry3d topFace(double x, double y, double yaw) const {
    Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
    body.translation() = Eigen::Vector3d(x, y, 0.175);
    body.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return body * vpp_world::faceFrame(cube, vpp_world::CubeFace::kPosZ);
  }

  vpp_task::Corners project(const Eigen::Isometry3d& camera_to_face) const {
    vpp_task::Corners c;
    for (int i = 0; i < 4; ++i) c[i] = vpp_world::project(camera, camera_to_face * points[i]);
    return c;
  }
};

// A servo step's trajectory: velocity held, then to rest within the acceleration; a stop has
// only the braking. Checked on the cubic Hermite spline a controller draws through it.
TEST(ServoStep, HoldsTheVelocityThenComesToRestWithinTheAcceleration) {
  const vpp_motion::ArmVector q = {0.1, 0.5, 0, -1.0, 0, 1.5, 0.2};
  const vpp_motion::ArmVector v = {0.3, -0.8, 0, 0.1, 0, 0, 0.05};
  const double accel = 4.0, h = 0.1;
  const auto step = vpp_task::servoStepTrajectory(q, v, h, h, accel);
  ASSERT_EQ(step.size(), 2u);
  EXPECT_DOUBLE_EQ(step[0].time, h);
  EXPECT_NEAR(step[0].position[1], q[1] + v[1] * h, 1e-12);
  EXPECT_EQ(step[0].velocity, v);
  const double braking = step[1].time - step[0].time;
  EXPECT_GE(braking, h);
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(step[1].velocity[j], 0.0);
    // Hermite from (p0, v0) to (p1, 0) over T: acceleration is linear, extremes at the ends.
    const double dp = step[1].position[j] - step[0].position[j], v0 = v[j], T = braking;
    const double a0 = (6 * dp - 4 * v0 * T) / (T * T), a1 = (-6 * dp + 2 * v0 * T) / (T * T);
    EXPECT_LE(std::abs(a0), accel + 1e-9) << j;
    EXPECT_LE(std::abs(a1), accel + 1e-9) << j;
  }
  const auto stop = vpp_task::servoStepTrajectory(q, v, 0, h, accel);
  ASSERT_EQ(stop.size(), 1u);
  EXPECT_DOUBLE_EQ(stop[0].time, braking);
  EXPECT_NEAR(stop[0].position[1], q[1] + v[1] * braking / 2, 1e-12);
  const auto still = vpp_task::servoStepTrajectory(q, vpp_motion::ArmVector{}, 0, h, accel);
  EXPECT_DOUBLE_EQ(still[0].time, h);
  EXPECT_EQ(still[0].position, q);
}

}  // namespace

namespace {

// The loop's ports over pure geometry: each frame the arm has moved for dt at the last
// commanded velocity; the face is seen where the pinhole model puts it, unless hidden.
struct KinematicServoWorld : vpp_task::ServoPorts {
  const Loop& loop;
  Eigen::Isometry3d face;
  vpp_motion::ArmVector q{}, qd{};
  double t = 0, dt = 0.01;
  bool hidden = false;
  int frames = 0, stops = 0;
  KinematicServoWorld(const Loop& l, const Eigen::Isometry3d& f, const vpp_motion::ArmVector& q0)
      : loop(l), face(f), q(q0) {}
  double now() override { return t; }
  bool nextFrame(double deadline, vpp_task::ServoFrame* frame) override {
    for (int i = 0; i < 7; ++i) q[i] += qd[i] * dt;
    t += dt;
    if (t > deadline) return false;
    ++frames;
    *frame = vpp_task::ServoFrame{};
    frame->status = "no_cube: hidden";
    if (hidden) return true;
    const Eigen::Isometry3d camera_to_face = loop.camera_kin.tipPose(q).inverse() * face;
    vpp_task::FaceSighting s;
    s.ok = true;
    s.cube_centre = vpp_task::cubeCentre(camera_to_face, loop.cube.edge);
    s.face_z = camera_to_face.linear().col(2);
    frame->faces.push_back(s);
    frame->corners.push_back(loop.project(camera_to_face));
    frame->poses.push_back(camera_to_face);
    return true;
  }
  vpp_motion::ArmVector joints() override { return q; }
  void commandVelocity(const vpp_motion::ArmVector& v) override { qd = v; }
  void stop() override { qd = vpp_motion::ArmVector{}, ++stops; }
};

}  // namespace

// The task's servo loop (runServoLoop, the code task_node runs) from 3 cm and 10 deg off
// the second-look pose, on the kinematic world.
TEST_F(Loop, ServoFromThreeCentimetresAndTenDegreesOffConvergesBelowHalfAPixel) {
  const Eigen::Isometry3d face = topFace(0.55, 0.05, 0.4);
  // The second-look pose: the camera 20 cm from the face along its normal, looking at
  // the face's centre, axes aligned with the face's.
  Eigen::Isometry3d desired = Eigen::Isometry3d::Identity();  // face in the camera frame
  desired.translation() = Eigen::Vector3d(-0.025, -0.025, 0.20);
  std::mt19937 rng(1);
  const Eigen::Isometry3d camera_goal = face * desired.inverse();
  // Start: the goal moved 3 cm sideways and turned 10 deg about an oblique axis.
  Eigen::Isometry3d start = camera_goal;
  start.translation() += Eigen::Vector3d(0.02, -0.02, 0.01);
  start.linear() =
      start.linear() *
      Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix();
  const auto ik = camera_kin.solveIk(start, kObserve, {}, &rng);
  ASSERT_TRUE(ik.ok);
  vpp_task::IbvsController servo(camera, points, desired);
  KinematicServoWorld world(*this, face, ik.q);
  vpp_task::ServoLoopConfig config;
  config.timeout_s = 30;
  const auto r =
      vpp_task::runServoLoop(world, camera_kin, servo, vpp_task::cubeCentre(face, cube.edge), config);
  std::printf("IBVS: %.1f px -> %.3f px in %d steps (%.2f s)\n", r.first_rms_px, r.final_rms_px, r.iterations,
              world.t);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.first_rms_px, 30.0);  // it really started far off
  EXPECT_LE(r.final_rms_px, 0.5);
  EXPECT_EQ(world.qd, vpp_motion::ArmVector{});  // stopped at the end
  const Eigen::Isometry3d reached = camera_kin.tipPose(world.q);
  EXPECT_LT((reached.translation() - camera_goal.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * camera_goal.linear()).angle(), 0.2 * M_PI / 180);
  EXPECT_TRUE(tool_kin.withinLimits(world.q));
}

// Already where the face should be seen: one frame, no motion, no stop sent (a stop is a
// 0.1 s trajectory the arm would wait through).
TEST_F(Loop, AFirstFrameWithinTheGoalEndsTheLoopWithoutMovingOrStopping) {
  const Eigen::Isometry3d face = topFace(0.55, 0.05, 0.4);
  Eigen::Isometry3d desired = Eigen::Isometry3d::Identity();
  desired.translation() = Eigen::Vector3d(-0.025, -0.025, 0.20);
  std::mt19937 rng(3);
  const auto ik = camera_kin.solveIk(face * desired.inverse(), kObserve, {}, &rng);
  ASSERT_TRUE(ik.ok);
  vpp_task::IbvsController servo(camera, points, desired);
  KinematicServoWorld world(*this, face, ik.q);
  vpp_task::ServoLoopConfig config;
  const auto r =
      vpp_task::runServoLoop(world, camera_kin, servo, vpp_task::cubeCentre(face, cube.edge), config);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(world.frames, 1);
  EXPECT_EQ(world.stops, 0);
  EXPECT_EQ(world.q, ik.q);
}

TEST_F(Loop, ServoLoopGivesUpOnALostCubeAndStopsAtItsTimeout) {
  const Eigen::Isometry3d face = topFace(0.55, 0.05, 0.4);
  Eigen::Isometry3d desired = Eigen::Isometry3d::Identity();
  desired.translation() = Eigen::Vector3d(-0.025, -0.025, 0.20);
  std::mt19937 rng(2);
  Eigen::Isometry3d start = face * desired.inverse();
  start.translation() += Eigen::Vector3d(0.02, 0.0, 0.0);
  const auto ik = camera_kin.solveIk(start, kObserve, {}, &rng);
  ASSERT_TRUE(ik.ok);
  const Eigen::Vector3d centre = vpp_task::cubeCentre(face, cube.edge);
  vpp_task::ServoLoopConfig config;
  {
    // The face hidden from the start: lost after max_lost_frames + 1 frames; the arm never
    // moved, so no stop was sent.
    vpp_task::IbvsController servo(camera, points, desired);
    KinematicServoWorld world(*this, face, ik.q);
    world.hidden = true;
    EXPECT_THROW(vpp_task::runServoLoop(world, camera_kin, servo, centre, config),
                 vpp_task::RetryableFailure);
    EXPECT_EQ(world.frames, config.max_lost_frames + 1);
    EXPECT_EQ(world.stops, 0);
  }
  {
    // Hidden once the arm moves: stopped at the first frame without it, and only then.
    vpp_task::IbvsController servo(camera, points, desired);
    struct HidingWorld : KinematicServoWorld {
      using KinematicServoWorld::KinematicServoWorld;
      void commandVelocity(const vpp_motion::ArmVector& v) override {
        KinematicServoWorld::commandVelocity(v);
        hidden = true;
      }
    } world(*this, face, ik.q);
    EXPECT_THROW(vpp_task::runServoLoop(world, camera_kin, servo, centre, config),
                 vpp_task::RetryableFailure);
    EXPECT_EQ(world.stops, 1);
    EXPECT_EQ(world.qd, vpp_motion::ArmVector{});
  }
  {
    // Too little time to converge: not converged, still stopped.
    config.timeout_s = 0.05;
    vpp_task::IbvsController servo(camera, points, desired);
    KinematicServoWorld world(*this, face, ik.q);
    const auto r = vpp_task::runServoLoop(world, camera_kin, servo, centre, config);
    EXPECT_FALSE(r.converged);
    EXPECT_GT(r.final_rms_px, config.rms_goal_px);
    EXPECT_LE(r.iterations, 5);
    EXPECT_EQ(world.qd, vpp_motion::ArmVector{});
  }
}

TEST_F(Loop, TwistsStayWithinTheSpeedLimitsAndJointsStopAtTheirLimits) {
  vpp_task::IbvsParams p;
  p.max_linear = 0.05;
  p.max_angular = 0.2;
  Eigen::Isometry3d desired = Eigen::Isometry3d::Identity();
  desired.translation() = Eigen::Vector3d(-0.025, -0.025, 0.20);
  vpp_task::IbvsController servo(camera, points, desired, p);
  Eigen::Isometry3d far = desired;
  far.translation() += Eigen::Vector3d(0.08, 0.05, 0.15);
  const auto st = servo.step(project(far), far);
  EXPECT_LE(st.twist.head<3>().norm(), 0.05 + 1e-12);
  EXPECT_LE(st.twist.tail<3>().norm(), 0.2 + 1e-12);
  EXPECT_GT(st.twist.norm(), 0.01);
  // A joint at its upper limit is not driven further up.
  vpp_motion::ArmVector q = kObserve;
  q[5] = camera_kin.limits()[5].upper;
  vpp_task::Twist t = vpp_task::Twist::Zero();
  for (int k = 0; k < 6; ++k) {
    t.setZero();
    t[k] = 0.05;
    for (double sign : {1.0, -1.0}) {
      const auto qd = vpp_task::cameraTwistToJointVelocities(camera_kin, q, sign * t, {});
      EXPECT_LE(qd[5], 1e-12);
      for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(qd[i]), 0.5 * camera_kin.limits()[i].velocity + 1e-12);
    }
  }
}
