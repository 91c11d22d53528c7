#include "vpp_world/robot_limits.h"

#include <urdf_parser/urdf_parser.h>

#include "vpp_world/config_error.h"

namespace vpp_world {

const std::vector<std::string>& armJointNames() {
  static const std::vector<std::string> names = {"iiwa_joint_1", "iiwa_joint_2", "iiwa_joint_3",
                                                 "iiwa_joint_4", "iiwa_joint_5", "iiwa_joint_6",
                                                 "iiwa_joint_7"};
  return names;
}

std::vector<JointLimit> loadJointLimits(const std::string& urdf_path, const std::vector<std::string>& names) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw ConfigError(urdf_path + ": cannot parse the URDF");
  std::vector<JointLimit> out;
  for (const std::string& name : names) {
    const auto j = model->getJoint(name);
    if (!j) throw ConfigError(urdf_path + ": has no joint '" + name + "'");
    if (!j->limits) throw ConfigError(urdf_path + ": joint '" + name + "' has no <limit>");
    out.push_back(
        JointLimit{name, j->limits->lower, j->limits->upper, j->limits->velocity, j->limits->effort});
  }
  return out;
}

}  // namespace vpp_world
