// Grasping on the move (runMovingGrasp) in a world of pure geometry: a cube's top face
// moving at the belt's speed, seen at 30 Hz a frame late, the arm integrating the commanded
// joint velocities; the fingers close in 0.25 s and hold what is within 6 mm of their centre.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <random>

#include "vpp_task/grasp.h"
#include "vpp_task/moving_grasp.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/task_config.h"

namespace {

using Status = vpp_task::MovingGraspResult::Status;

struct MovingWorld : vpp_task::MovingGraspPorts {
  vpp_motion::Kinematics camera_kin{VPP_URDF, "camera_optical"};
  vpp_motion::Kinematics tool_kin{VPP_URDF, "tool"};
  vpp_world::CubeSpec cube = vpp_world::loadCubeSpec(std::string(VPP_CONFIG_DIR) + "/cube.yaml");
  vpp_world::PinholeIntrinsics camera = vpp_world::intrinsicsFromFovy(60, 1024, 1024);
  std::array<Eigen::Vector3d, 4> points = vpp_world::blueCornersInFaceFrame(cube);
  Eigen::Isometry3d face0;                                     // the top face at t = 0
  Eigen::Vector3d belt_velocity = Eigen::Vector3d(0, 0.2, 0);  // m/s
  double stop_at = 1e9;  // s: the belt starts stopping then, at 0.5 m/s^2 (scene.yaml's)
  vpp_motion::ArmVector q{}, qd{};
  double t = 0, frame_dt = 1.0 / 30, latency = 1.0 / 30;
  std::deque<std::pair<double, vpp_motion::ArmVector>> history;
  double close_started = -1;
  bool encoder = true;
  int stops = 0;

  double speedAt(double at) const {
    return std::max(0.0, belt_velocity.norm() - 0.5 * std::max(0.0, at - stop_at));
  }
  double travel(double at) const {  // m by `at`
    const double v = belt_velocity.norm(), braking = std::clamp(at - stop_at, 0.0, v / 0.5);
    return v * std::min(at, stop_at) + v * braking - 0.25 * braking * braking;
  }
  Eigen::Isometry3d faceAt(double at) const {
    return Eigen::Translation3d(belt_velocity.normalized() * travel(at)) * face0;
  }
  Eigen::Vector3d graspPoint(double at) const {
    return vpp_task::cubeCentre(faceAt(at), cube.edge) + Eigen::Vector3d(0, 0, 0.01);
  }
  double now() override { return t; }
  bool nextFrame(double deadline, vpp_task::ServoFrame* frame) override {
    for (int s = 0; s < 10; ++s) {
      for (int i = 0; i < 7; ++i) q[i] += qd[i] * frame_dt / 10;
      t += frame_dt / 10;
      history.emplace_back(t, q);
    }
    while (history.size() > 200) history.pop_front();
    if (t > deadline) return false;
    *frame = vpp_task::ServoFrame{};
    frame->stamp = t - latency;
    const Eigen::Isometry3d camera_to_face =
        camera_kin.tipPose(jointsAt(frame->stamp)).inverse() * faceAt(frame->stamp);
    frame->status = "no_cube";
    vpp_task::Corners c;
    for (int i = 0; i < 4; ++i) c[i] = vpp_world::project(camera, camera_to_face * points[i]);
    for (const auto& px : c)
      if (px.x() < 0 || px.y() < 0 || px.x() > camera.width || px.y() > camera.height ||
          camera_to_face.translation().z() < 0.03)
        return true;  // cut by the border: not seen
    vpp_task::FaceSighting s;
    s.ok = true;
    s.cube_centre = vpp_task::cubeCentre(camera_to_face, cube.edge);
    s.face_z = camera_to_face.linear().col(2);
    frame->faces.push_back(s);
    frame->corners.push_back(c);
    frame->poses.push_back(camera_to_face);
    return true;
  }
  vpp_motion::ArmVector joints() override { return q; }
  vpp_motion::ArmVector jointsAt(double stamp) override {
    for (auto it = history.rbegin(); it != history.rend(); ++it)
      if (it->first <= stamp + 1e-9) return it->second;
    return history.empty() ? q : history.front().second;
  }
  std::optional<vpp_task::BeltReading> belt_reading() const {
    return vpp_task::BeltReading{t, travel(t), speedAt(t)};
  }
  std::optional<vpp_task::BeltReading> belt() override { return encoder ? belt_reading() : std::nullopt; }
  void commandVelocity(const vpp_motion::ArmVector& v) override { qd = v; }
  void stop() override { qd = vpp_motion::ArmVector{}, ++stops; }
  void startClose(double) override { close_started = t; }
  bool closeDone(bool* holding) override {
    if (close_started < 0 || t - close_started < 0.25) return false;
    const Eigen::Vector3d off = tool_kin.tipPose(q).translation() - graspPoint(t);
    *holding = off.head<2>().norm() < 0.006 && std::abs(off.z()) < 0.006;
    return true;
  }

  // The tool at the close in the face frame: straight down, along the face's x, 1 cm above the centre.
  Eigen::Isometry3d toolInFace() const {
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d x = face0.linear().col(0), z(0, 0, -1);
    tool.linear().col(0) = x;
    tool.linear().col(2) = z;
    tool.linear().col(1) = z.cross(x);
    tool.translation() = graspPoint(0);
    return face0.inverse() * tool;
  }
  // The arm with the tool `h` above the close at t = 0, `off` aside.
  void startAbove(double h, const Eigen::Vector3d& off) {
    const Eigen::Isometry3d tool = face0 * toolInFace();
    Eigen::Isometry3d want = tool;
    want.translation() += Eigen::Vector3d(0, 0, h) + off;
    std::mt19937 rng(1);
    const auto ik =
        tool_kin.solveIk(want, vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe, {}, &rng);
    ASSERT_TRUE(ik.ok);
    q = ik.q;
    history.emplace_back(t, q);
  }
  vpp_task::MovingGraspResult run(const vpp_task::MovingGraspConfig& c) {
    const Eigen::Isometry3d camera_in_tool = tool_kin.tipPose(q).inverse() * camera_kin.tipPose(q);
    // The look: the face at t = 0; from the images alone its speed is known to 10 %.
    const Eigen::Vector3d seen_velocity = encoder ? belt_velocity : Eigen::Vector3d(1.1 * belt_velocity);
    return vpp_task::runMovingGrasp(*this, camera_kin, tool_kin, camera, points, face0,
                                    vpp_task::cubeCentre(face0, cube.edge), 0.0, seen_velocity, toolInFace(),
                                    camera_in_tool, c);
  }
};

Eigen::Isometry3d topFace(const vpp_world::CubeSpec& cube, double x, double y, double yaw) {
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(x, y, 0.195);
  body.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return body * vpp_world::faceFrame(cube, vpp_world::CubeFace::kPosZ);
}

// From the encoder and from the images alone, at the speeds: the fingers close within
// a millimetre of where the cube is then, and hold it.
TEST(MovingGrasp, ClosesOnACubeMovingAtTheBeltsSpeedWithinAMillimetre) {
  for (const bool encoder : {true, false}) {
    for (const double speed : {0.05, 0.15, 0.3}) {
      MovingWorld w;
      w.encoder = encoder;
      w.belt_velocity = Eigen::Vector3d(0, speed, 0);
      w.face0 = topFace(w.cube, 0.62, -0.30, 0.4);
      w.startAbove(0.20, Eigen::Vector3d(0.01, 0.02, 0));
      vpp_task::MovingGraspConfig c;
      c.use_encoder = encoder;
      const auto r = w.run(c);
      const std::string what = (encoder ? "encoder, " : "images, ") + std::to_string(speed) + " m/s";
      ASSERT_EQ(r.status, Status::kHeld) << what << ": " << r.message;
      const Eigen::Vector3d err = r.tool_at_close - w.graspPoint(r.closed_at);
      std::printf(
          "%s: closed %.1f s in, %.2f mm off (estimate %.2f mm), %d sightings\n", what.c_str(), r.closed_at,
          1e3 * err.norm(),
          1e3 * (r.estimate_at_close - (w.graspPoint(r.closed_at) - Eigen::Vector3d(0, 0, 0.01))).norm(),
          r.sightings);
      EXPECT_LT(err.head<2>().norm(), 0.001) << what;
      EXPECT_LT(std::abs(err.z()), 0.002) << what;
      EXPECT_NEAR(r.velocity_at_close.y(), speed, 0.01) << what;
      EXPECT_GE(w.stops, 1) << "the arm is stopped at the end";
    }
  }
}

// The belt stops (ramping down as scene.yaml's) while the arm descends: the encoder shows it
// at once, the cube is still taken. From the images alone, a stop while the face is in view
// is followed; one in the blind last part of the descent is not (the estimate runs on).
TEST(MovingGrasp, TheBeltStoppingMidDescentStillEndsInAGrasp) {
  for (const bool encoder : {true, false}) {
    MovingWorld w;
    w.encoder = encoder;
    w.belt_velocity = Eigen::Vector3d(0, 0.15, 0);
    w.face0 = topFace(w.cube, 0.62, -0.30, -0.3);
    w.startAbove(0.20, Eigen::Vector3d::Zero());
    vpp_task::MovingGraspConfig c;
    c.use_encoder = encoder;
    // With the encoder the belt stops after the descent began; from the images it stops while
    // the arm tracks, which holds the descent off (a strict alignment) until the filter follows.
    w.stop_at = 0.3;
    if (!encoder) c.align_px = 4;
    const auto r = w.run(c);
    const Eigen::Vector3d off = r.tool_at_close - w.graspPoint(r.closed_at);
    std::printf("%s: descent at %.2f s, closed at %.2f s, %.2f mm off\n", encoder ? "encoder" : "images",
                r.descent_at, r.closed_at, 1e3 * off.norm());
    ASSERT_EQ(r.status, Status::kHeld) << (encoder ? "encoder: " : "images: ") << r.message;
    if (encoder) {
      EXPECT_LT(r.descent_at, w.stop_at) << "stopped mid-descent";
      EXPECT_GT(r.closed_at, w.stop_at);
    }
    EXPECT_LT(off.head<2>().norm(), 0.002);
  }
}

// A cube that would pass the window's end before the close is let go, the arm stopped.
TEST(MovingGrasp, ACubeThatWouldLeaveTheWindowIsLetGo) {
  MovingWorld w;
  w.belt_velocity = Eigen::Vector3d(0, 0.3, 0);
  w.face0 = topFace(w.cube, 0.62, 0.20, 0.0);
  w.startAbove(0.20, Eigen::Vector3d::Zero());
  vpp_task::MovingGraspConfig c;
  c.window_end = 0.30;
  const auto r = w.run(c);
  EXPECT_EQ(r.status, Status::kLeftWindow) << r.message;
  EXPECT_LT(r.closed_at, 0);
  EXPECT_LT(w.graspPoint(w.t).y(), 0.30 + 0.3 * 0.5) << "given up before it was chased far";
  EXPECT_GE(w.stops, 1);
}

TEST(MovingTarget, TheEncoderCarriesASightingAlongTheBelt) {
  vpp_task::MovingTargetEstimate e(Eigen::Vector3d::UnitY(), true);
  EXPECT_FALSE(e.addSighting(0.0, Eigen::Vector3d(0.6, 0, 0.2))) << "no encoder reading yet";
  e.addBelt({0.0, 1.0, 0.2});
  e.addBelt({0.1, 1.02, 0.2});
  EXPECT_TRUE(e.addSighting(0.05, Eigen::Vector3d(0.6, 0.0, 0.2)));
  ASSERT_TRUE(e.ready());
  EXPECT_LT((e.position(0.55) - Eigen::Vector3d(0.6, 0.1, 0.2)).norm(), 1e-4);
  EXPECT_NEAR(e.velocity().y(), 0.2, 1e-3);
}

}  // namespace
