// The detector on frames from the product's own renderer (vpp_sim), against ground truth:
// the camera at q_observe looking straight down, cubes on the table.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration_views.h"
#include "vpp_perception/detector.h"
#include "vpp_sim/simulator.h"
#include "vpp_world/task_config.h"

using namespace vpp_perception;

namespace {

struct Rendered {
  cv::Mat rgb;
  Eigen::Isometry3d camera_T_face;  // truth
};

class RenderedFrames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
    scene.sim.controller.initial_arm = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
    sim_ = new vpp_sim::Simulator(scene, vpp_sim::GlBackend::kOsmesa);
  }
  static void TearDownTestSuite() { delete sim_; }

  static Intrinsics intrinsics() { return fromPinhole(sim_->wristIntrinsics()); }

  static Rendered render(double x, double y, double yaw) {
    const double z = sim_->scene().scene.spawn_regions.at("table").z;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    EXPECT_TRUE(sim_->spawnCubes({vpp_sim::CubePose{"", Eigen::Vector3d(x, y, z), q}}).ok());
    for (int i = 0; i < 30; ++i) sim_->step();
    const vpp_sim::CubePose cube = sim_->cubePoses().at(0);
    const Eigen::Isometry3d world_T_cube = Eigen::Translation3d(cube.position) * cube.orientation;
    Rendered r;
    r.camera_T_face = sim_->wristCameraPose().inverse() * world_T_cube *
                      vpp_world::faceFrame(sim_->scene().cube, vpp_world::CubeFace::kPosZ);
    vpp_sim::RgbImage img;
    sim_->renderWrist(&img);
    r.rgb = cv::Mat(img.height, img.width, CV_8UC3, img.data.data()).clone();
    return r;
  }

  static vpp_sim::Simulator* sim_;
};
vpp_sim::Simulator* RenderedFrames::sim_ = nullptr;

}  // namespace

TEST_F(RenderedFrames, EveryPoseMethodIsWithin1mmAndHalfADegreeLookingStraightDown) {
  const struct {
    double x, y, yaw;
  } spots[] = {{0.545, 0.0, 0.3}, {0.46, 0.11, -1.1}, {0.63, -0.12, 2.4}, {0.60, 0.13, -2.9}};
  for (const auto& s : spots) {
    const Rendered r = render(s.x, s.y, s.yaw);
    for (PoseMethod m :
         {PoseMethod::kVisp, PoseMethod::kPosit, PoseMethod::kPositBaseline, PoseMethod::kIppe}) {
      DetectorOptions o;
      o.pose_method = m;
      const Detections d = detectCubes(r.rgb, intrinsics(), sim_->scene().cube, o);
      ASSERT_GE(d.chosen, 0) << poseMethodName(m) << " at " << s.x << ", " << s.y;
      const FaceDetection& f = d.faces[d.chosen];
      const double pos_mm = 1e3 * (f.camera_T_face.translation() - r.camera_T_face.translation()).norm();
      const double rot_deg =
          Eigen::AngleAxisd(f.camera_T_face.linear().transpose() * r.camera_T_face.linear()).angle() * 180 /
          M_PI;
      std::printf("%-10s at (%.3f, %.3f): %.3f mm, %.3f deg\n", poseMethodName(m), s.x, s.y, pos_mm, rot_deg);
      // The report's variant assumes the face square to the optical axis, which holds only
      // at the image centre (report 4.1): it gets looser bounds.
      const bool seed = m == PoseMethod::kPositBaseline;
      EXPECT_LT(pos_mm, seed ? 3.0 : 1.0) << poseMethodName(m) << " at " << s.x << ", " << s.y;
      EXPECT_LT(rot_deg, seed ? 2.0 : 0.5) << poseMethodName(m) << " at " << s.x << ", " << s.y;
      // The cube's centre sits 25 mm behind the face's centre.
      const Eigen::Vector3d face_centre = f.camera_T_face * Eigen::Vector3d(0.025, 0.025, 0);
      EXPECT_NEAR((f.camera_T_cube.translation() - face_centre).norm(), 0.025, 1e-9);
    }
  }
}

// Two cubes face to face (0, 0.5 and 2 mm apart, the pair turned): their blue top faces
// are kept apart by the red borders along the touching edges, so each is found on its own
// with its own pose, as a lone cube's is.
TEST_F(RenderedFrames, TouchingCubesAreSeparatedByTheirBorders) {
  const double z = sim_->scene().scene.spawn_regions.at("table").z, edge = sim_->scene().cube.edge;
  for (const double gap : {0.0, 0.0005, 0.002}) {
    for (const double yaw : {0.0, 0.7, -2.2}) {
      const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      const Eigen::Vector3d a(0.53, 0.02, z), b = a + q * Eigen::Vector3d(edge + gap, 0, 0);
      ASSERT_TRUE(sim_->spawnCubes({vpp_sim::CubePose{"", a, q}, vpp_sim::CubePose{"", b, q}}).ok());
      for (int i = 0; i < 30; ++i) sim_->step();
      vpp_sim::RgbImage img;
      sim_->renderWrist(&img);
      const cv::Mat rgb = cv::Mat(img.height, img.width, CV_8UC3, img.data.data()).clone();
      const Detections d = detectCubes(rgb, intrinsics(), sim_->scene().cube, DetectorOptions{});
      const auto cubes = sim_->cubePoses();
      EXPECT_EQ(cubes.size(), 2u) << "gap " << gap << ", yaw " << yaw;
      for (const auto& cube : cubes) {
        const Eigen::Isometry3d truth = sim_->wristCameraPose().inverse() *
                                        Eigen::Translation3d(cube.position) * cube.orientation *
                                        vpp_world::faceFrame(sim_->scene().cube, vpp_world::CubeFace::kPosZ);
        const FaceDetection* best = nullptr;
        double best_mm = 1e9;
        for (const auto& f : d.faces) {
          const double mm = 1e3 * (f.camera_T_face.translation() - truth.translation()).norm();
          if (mm < best_mm) best_mm = mm, best = &f;
        }
        ASSERT_TRUE(best) << "gap " << gap << ", yaw " << yaw << ": no face found";
        const double deg =
            Eigen::AngleAxisd(best->camera_T_face.linear().transpose() * truth.linear()).angle() * 180 / M_PI;
        std::printf("touching, gap %.1f mm, yaw %.1f: top face at %.3f mm, %.3f deg\n", gap * 1e3, yaw,
                    best_mm, deg);
        EXPECT_LT(best_mm, 1.0) << "gap " << gap << ", yaw " << yaw;
        // A lone cube's bound is 0.5 deg; the neighbour's border beside this one's costs up to
        // 0.3 deg more (0.71 deg measured at a 0.5 mm gap, yaw 0).
        EXPECT_LT(deg, 1.0) << "gap " << gap << ", yaw " << yaw;
      }
    }
  }
}

// Radial distortion carried in the intrinsics is undone by the detector: a frame warped
// with k1 = +-0.05 gives the same pose as the ideal one.
TEST_F(RenderedFrames, RadialDistortionInTheIntrinsicsIsUndone) {
  const Rendered r = render(0.62, 0.11, 0.8);
  const Intrinsics ideal = intrinsics();
  for (double k1 : {0.05, -0.05}) {
    Intrinsics k = ideal;
    k.distortion[0] = k1;
    std::vector<cv::Point2f> grid, undistorted;
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) grid.emplace_back(static_cast<float>(u), static_cast<float>(v));
    }
    const cv::Matx33d kmat(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    cv::undistortPoints(grid, undistorted, kmat, std::vector<double>{k1, 0, 0, 0, 0}, cv::noArray(), kmat);
    cv::Mat map_u(k.height, k.width, CV_32F), map_v(k.height, k.width, CV_32F);
    for (int i = 0; i < k.width * k.height; ++i) {
      map_u.at<float>(i / k.width, i % k.width) = undistorted[i].x;
      map_v.at<float>(i / k.width, i % k.width) = undistorted[i].y;
    }
    cv::Mat warped;
    cv::remap(r.rgb, warped, map_u, map_v, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    const Detections with = detectCubes(warped, k, sim_->scene().cube, DetectorOptions{});
    const Detections without = detectCubes(warped, ideal, sim_->scene().cube, DetectorOptions{});
    ASSERT_GE(with.chosen, 0);
    const double err =
        (with.faces[with.chosen].camera_T_face.translation() - r.camera_T_face.translation()).norm();
    EXPECT_LT(err, 0.001) << "k1 " << k1;
    if (without.chosen >= 0) {
      const double ignored =
          (without.faces[without.chosen].camera_T_face.translation() - r.camera_T_face.translation()).norm();
      EXPECT_GT(ignored, 2 * err) << "ignoring the distortion must cost accuracy (k1 " << k1 << ")";
    }
  }
}

// The calibration tool's core on simulated checkerboard views recovers the compiled
// camera model within 0.1 % (in place of the report's MATLAB calibration).
TEST(Calibration, RecoversTheWristCameraWithinATenthOfAPercent) {
  const Checkerboard board;
  vpp_world::PinholeIntrinsics truth;
  const std::vector<cv::Mat> views =
      checkerboardViews(VPP_URDF, VPP_CONFIG_DIR, board, vpp_sim::GlBackend::kOsmesa, &truth);
  const CalibrationResult r = calibrateFromViews(views, board, true);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GE(r.views_used, 10);
  EXPECT_LT(std::abs(r.intrinsics.fx - truth.fx) / truth.fx, 1e-3) << r.intrinsics.fx;
  EXPECT_LT(std::abs(r.intrinsics.fy - truth.fy) / truth.fy, 1e-3) << r.intrinsics.fy;
  EXPECT_LT(std::abs(r.intrinsics.cx - truth.cx) / truth.cx, 1e-3) << r.intrinsics.cx;
  EXPECT_LT(std::abs(r.intrinsics.cy - truth.cy) / truth.cy, 1e-3) << r.intrinsics.cy;
  // Too few views is refused, not guessed.
  EXPECT_FALSE(calibrateFromViews(std::vector<cv::Mat>(views.begin(), views.begin() + 2), board, true).ok);
  EXPECT_FALSE(calibrateFromViews({}, board, true).ok);
}
