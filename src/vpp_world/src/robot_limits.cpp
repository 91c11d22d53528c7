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

bool isUrdfText(const std::string& urdf) {
  const size_t first = urdf.find_first_not_of(" \t\r\n");
  return first != std::string::npos && urdf[first] == '<';
}

std::string urdfName(const std::string& urdf) { return isUrdfText(urdf) ? "the URDF text" : urdf; }

std::vector<JointLimit> loadJointLimits(const std::string& urdf, const std::vector<std::string>& names) {
  const std::string urdf_path = urdfName(urdf);
  const urdf::ModelInterfaceSharedPtr model =
      isUrdfText(urdf) ? urdf::parseURDF(urdf) : urdf::parseURDFFile(urdf);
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
