// handeye_node on the simulator with the camera off its URDF mount: the file it writes is
// the simulator's true mount (the URDF's moved by the mount error) within 0.3 mm and
// 0.03 deg, and a file the task could load. The truth is read here, in the test only.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <fstream>

#include "vpp_perception/handeye.h"
#include "vpp_sim/sim_options.h"
#include "vpp_world/camera_mount.h"

namespace {

bool exists(const std::string& path) { return std::ifstream(path).good(); }

}  // namespace

TEST(HandEyeNode, TheWrittenMountIsTheSimulatorsTrueOne) {
  ros::NodeHandle pnh("~");
  std::string out_file, mount_error;
  ASSERT_TRUE(pnh.getParam("out_file", out_file));
  ASSERT_TRUE(pnh.getParam("mount_error", mount_error));
  // The node needs about a minute; it writes the file once, at the end.
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(360);
  while (!exists(out_file) && ros::WallTime::now() < end && ros::ok()) ros::WallDuration(0.5).sleep();
  ASSERT_TRUE(exists(out_file)) << "handeye_node wrote no " << out_file;
  ros::WallDuration(0.5).sleep();  // the write is a few lines: let it finish
  const vpp_world::CameraMount got = vpp_world::loadCameraMount(out_file);
  const vpp_world::CameraMount nominal = vpp_world::nominalCameraMount(VPP_URDF);
  const Eigen::Isometry3d truth =
      nominal.hand_T_optical * vpp_sim::parseCameraMountError(mount_error).transform();
  const double err_mm = vpp_perception::translationErrorMm(got.hand_T_optical, truth);
  const double err_deg = vpp_perception::rotationErrorDeg(got.hand_T_optical, truth);
  std::printf("hand-eye: %d poses, residual %.4f mm %.5f deg, error %.4f mm %.5f deg (nominal %.2f mm off)\n",
              got.poses, got.residual_mm, got.residual_deg, err_mm, err_deg,
              vpp_perception::translationErrorMm(nominal.hand_T_optical, truth));
  EXPECT_GE(got.poses, 5);
  EXPECT_LT(err_mm, 0.3);
  EXPECT_LT(err_deg, 0.03);
  // And the URDF with it carries the mount.
  const vpp_world::CameraMount in_urdf =
      vpp_world::nominalCameraMount(vpp_world::urdfWithCameraMount(VPP_URDF, out_file));
  EXPECT_LT(vpp_perception::translationErrorMm(in_urdf.hand_T_optical, got.hand_T_optical), 1e-6);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_handeye_node");
  // A file from an earlier run must not pass for this one.
  ros::NodeHandle pnh("~");
  std::string out_file;
  if (pnh.getParam("out_file", out_file)) std::remove(out_file.c_str());
  return RUN_ALL_TESTS();
}
