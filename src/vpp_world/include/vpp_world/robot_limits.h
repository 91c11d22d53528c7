// The arm's joint names and limits, read from the URDF (their one home).
#pragma once

#include <string>
#include <vector>

namespace vpp_world {

constexpr int kArmJoints = 7;

struct JointLimit {
  std::string name;
  double lower = 0, upper = 0;  // rad (or m)
  double velocity = 0;          // rad/s (or m/s)
  double effort = 0;            // N m (or N)
};

// "iiwa_joint_1" .. "iiwa_joint_7", base to flange.
const std::vector<std::string>& armJointNames();

// `urdf` everywhere below is a file path or the URDF's XML text itself (what
// urdfWithCameraMount gives, or a robot_description): text starts with '<'.
bool isUrdfText(const std::string& urdf);
std::string urdfName(const std::string& urdf);  // the path, or "the URDF text", for messages

// Limits of the named joints, in the order given; throws ConfigError if the URDF cannot
// be parsed or a joint is missing or has no limits.
std::vector<JointLimit> loadJointLimits(const std::string& urdf, const std::vector<std::string>& names);

}  // namespace vpp_world
