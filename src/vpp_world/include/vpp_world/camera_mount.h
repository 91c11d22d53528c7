// The wrist camera's mount on the hand: the URDF's nominal one until a hand-eye
// calibration file (written by `make handeye`) overrides it. The file holds the optical
// frame in the hand link (the URDF camera_joint's parent); urdfWithCameraMount puts it into
// the URDF's camera_joint, so every node and robot_state_publisher see the same mount.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace vpp_world {

constexpr const char* kCameraJoint = "camera_joint";  // hand -> camera_link, the one calibrated
constexpr const char* kOpticalFrame = "camera_optical";

struct CameraMount {
  std::string hand = "gripper_base";  // the camera_joint's parent link
  Eigen::Isometry3d hand_T_optical = Eigen::Isometry3d::Identity();
  int poses = 0;  // of the calibration
  double residual_mm = 0, residual_deg = 0;
  std::string stamp;  // when it was measured
};

// Reads / writes the calibration file (YAML); read throws ConfigError naming the key.
CameraMount loadCameraMount(const std::string& yaml_path);
void writeCameraMount(const std::string& yaml_path, const CameraMount& mount);

// The nominal mount of a URDF (path or text): hand -> camera_optical through its joints.
CameraMount nominalCameraMount(const std::string& urdf);

// The URDF's text with camera_joint's origin set so that hand -> camera_optical is the
// file's; `mount_path` empty: the URDF's text unchanged. Throws ConfigError if the URDF
// has no camera_joint, its parent is not the file's hand, or the file is bad.
std::string urdfWithCameraMount(const std::string& urdf_path, const std::string& mount_path);

}  // namespace vpp_world
