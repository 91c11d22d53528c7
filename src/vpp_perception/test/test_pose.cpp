// Each pose method against exact synthetic projections of the face's model points.
#include <gtest/gtest.h>

#include <random>

#include "test_camera.h"
#include "vpp_perception/perception_node_params.h"
#include "vpp_perception/pose.h"
#include "vpp_world/cube_model.h"

using namespace vpp_perception;
using vpp_perception_test::camera;
using vpp_perception_test::cube;

namespace {

std::array<Eigen::Vector3d, 4> model() { return vpp_world::blueCornersInFaceFrame(cube()); }

// A face pose `distance` in front of the camera, tilted by `tilt` about a random axis
// in the image plane and turned by `yaw` about the optical axis, offset sideways.
Eigen::Isometry3d facePose(std::mt19937& rng, double tilt_max) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double yaw = M_PI * u(rng), dir = M_PI * u(rng), tilt = tilt_max * std::abs(u(rng));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.3 + 0.1 * u(rng));
  t.linear() = (Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(dir), std::sin(dir), 0)) *
                Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  return t;
}

Quad projectModel(const Eigen::Isometry3d& pose, const Intrinsics& k) {
  Quad q;
  const auto m = model();
  for (int i = 0; i < 4; ++i) q[i] = k.project(pose * m[i]);
  return q;
}

double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace

TEST(Pose, ExactOnNoiseFreeProjectionsForTheGeneralMethods) {
  const Intrinsics k = camera();
  std::mt19937 rng(11);
  for (PoseMethod m : {PoseMethod::kVisp, PoseMethod::kPosit, PoseMethod::kIppe}) {
    double worst_t = 0, worst_r = 0;
    for (int n = 0; n < 200; ++n) {
      const Eigen::Isometry3d truth = facePose(rng, 60 * M_PI / 180);
      const PoseResult r = estimatePose(m, model(), projectModel(truth, k), k);
      ASSERT_TRUE(r.ok) << poseMethodName(m) << " trial " << n;
      const double et = (r.camera_T_face.translation() - truth.translation()).norm();
      if (et > 1e-6) {
        ADD_FAILURE() << poseMethodName(m) << " trial " << n << " off by " << et << " m, rms "
                      << r.reprojection_rms_px << " px, face normal z " << truth.linear()(2, 2) << ", at "
                      << truth.translation().transpose();
      }
      worst_t = std::max(worst_t, et);
      worst_r = std::max(worst_r, rotationError(r.camera_T_face, truth));
    }
    EXPECT_LT(worst_t, 1e-9) << poseMethodName(m) << " metres";
    EXPECT_LT(worst_r, 1e-9) << poseMethodName(m) << " radians";
  }
}

// The report's variant takes sqrt(|I0 . J0|), which turns round-off into 1e-8 rad: it is
// held to 1e-7 where it is valid and shown wrong where it is not.
TEST(Pose, TheSeedVariantIsRightOnlyWhenLookingStraightAtTheFace) {
  const Intrinsics k = camera();
  std::mt19937 rng(5);
  for (int n = 0; n < 50; ++n) {
    const Eigen::Isometry3d truth = facePose(rng, 0.0);  // optical axis along the face normal
    const PoseResult r = estimatePose(PoseMethod::kPositBaseline, model(), projectModel(truth, k), k);
    ASSERT_TRUE(r.ok);
    EXPECT_LT((r.camera_T_face.translation() - truth.translation()).norm(), 1e-7);
    EXPECT_LT(rotationError(r.camera_T_face, truth), 1e-7);
  }
  // Tilted 30 degrees it is wrong (the report's own limitation, report 4.1).
  Eigen::Isometry3d tilted = Eigen::Isometry3d::Identity();
  tilted.translation() = Eigen::Vector3d(0, 0, 0.3);
  tilted.linear() = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const PoseResult seed = estimatePose(PoseMethod::kPositBaseline, model(), projectModel(tilted, k), k);
  const PoseResult full = estimatePose(PoseMethod::kPosit, model(), projectModel(tilted, k), k);
  ASSERT_TRUE(full.ok);
  EXPECT_LT(rotationError(full.camera_T_face, tilted), 1e-9);
  EXPECT_TRUE(!seed.ok || rotationError(seed.camera_T_face, tilted) > 1e-3);
}

TEST(Pose, MethodNamesRoundTrip) {
  for (PoseMethod m :
       {PoseMethod::kVisp, PoseMethod::kPosit, PoseMethod::kPositBaseline, PoseMethod::kIppe}) {
    PoseMethod back;
    ASSERT_TRUE(parsePoseMethod(poseMethodName(m), &back));
    EXPECT_EQ(back, m);
  }
  PoseMethod unused;
  EXPECT_FALSE(parsePoseMethod("epnp", &unused));
}

TEST(PoseMethods, EveryDeclaredChoiceOfThePoseMethodParameterIsAMethod) {
  const auto specs = vpp_perception::perceptionNodeParams();
  const vpp_ros::ParamSpec& spec = vpp_ros::findSpec(specs, "pose_method");
  for (const auto& name : spec.choices) {
    vpp_perception::PoseMethod m;
    ASSERT_TRUE(vpp_perception::parsePoseMethod(name, &m)) << name;
    EXPECT_EQ(name, vpp_perception::poseMethodName(m));
  }
  vpp_perception::PoseMethod m;
  EXPECT_FALSE(vpp_perception::parsePoseMethod("posit_seed", &m));  // the old name is gone
}
