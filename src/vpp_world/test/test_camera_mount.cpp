// The calibrated camera mount: file round trip and its place in the URDF.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "vpp_world/camera_mount.h"
#include "vpp_world/config_error.h"

using namespace vpp_world;

namespace {

std::string tempPath(const char* name) { return std::string(testing::TempDir()) + name; }

}  // namespace

TEST(CameraMount, TheNominalMountIsTheUrdfsChainFromTheHand) {
  const CameraMount m = nominalCameraMount(VPP_URDF);
  EXPECT_EQ(m.hand, "gripper_base");
  // camera_joint (0.065, 0, 0.075), the optical frame looking along the hand's z.
  EXPECT_NEAR(m.hand_T_optical.translation().x(), 0.065, 1e-12);
  EXPECT_NEAR(m.hand_T_optical.translation().z(), 0.075, 1e-12);
  EXPECT_NEAR(m.hand_T_optical.linear().col(2).z(), 1.0, 1e-12);
}

TEST(CameraMount, ACalibratedMountReplacesTheUrdfsAndNothingElse) {
  CameraMount want = nominalCameraMount(VPP_URDF);
  want.hand_T_optical = want.hand_T_optical * Eigen::Translation3d(0.003, -0.003, 0.0027) *
                        Eigen::AngleAxisd(0.035, Eigen::Vector3d(1, -1, 0.8).normalized());
  want.poses = 12;
  want.residual_mm = 0.01;
  const std::string path = tempPath("mount.yaml");
  writeCameraMount(path, want);
  const CameraMount read = loadCameraMount(path);
  EXPECT_EQ(read.poses, 12);
  EXPECT_TRUE(read.hand_T_optical.isApprox(want.hand_T_optical, 1e-8));
  const std::string xml = urdfWithCameraMount(VPP_URDF, path);
  const CameraMount got = nominalCameraMount(xml);
  EXPECT_LT((got.hand_T_optical.translation() - want.hand_T_optical.translation()).norm(), 1e-8);
  EXPECT_LT(Eigen::AngleAxisd(got.hand_T_optical.linear().transpose() * want.hand_T_optical.linear()).angle(),
            1e-8);
  // The rest of the URDF is as it was.
  const std::string plain = urdfWithCameraMount(VPP_URDF, "");
  EXPECT_EQ(plain.size() > 1000, true);
  EXPECT_NEAR(static_cast<double>(xml.size()), static_cast<double>(plain.size()), 80);
  EXPECT_NE(xml.find("camera_optical_joint"), std::string::npos);
}

TEST(CameraMount, BadFilesAreRefusedNamingTheKey) {
  const std::string path = tempPath("bad_mount.yaml");
  std::ofstream(path) << "hand: iiwa_link_7\nframe: camera_optical\ntranslation: [0, 0, 0.1]\n"
                         "rotation_xyzw: [0, 0, 0, 1]\n";
  EXPECT_THROW(urdfWithCameraMount(VPP_URDF, path), ConfigError);  // not the camera_joint's parent
  std::ofstream(path) << "hand: gripper_base\nframe: camera_optical\ntranslation: [0, 0, 0.1]\n"
                         "rotation_xyzw: [0, 0, 0.5, 1]\n";
  try {
    loadCameraMount(path);
    FAIL() << "a non-unit quaternion was taken";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rotation_xyzw"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadCameraMount(tempPath("missing.yaml")), ConfigError);
}
