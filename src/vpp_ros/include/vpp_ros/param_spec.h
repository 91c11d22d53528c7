// A node's private parameters, declared once: name, type, default, range, unit and what it
// does. ParamReader reads against these declarations and the package READMEs' parameter
// tables are generated from them (markdownTable; test/test_param_docs.cpp checks them).
// ROS-free.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

namespace vpp_ros {

enum class ParamType { kNumber, kInteger, kFlag, kChoice, kText };

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kText;
  double number_default = 0;  // kNumber, kInteger, kFlag (0 or 1)
  double min = 0, max = 0;    // kNumber, kInteger: the accepted range
  std::string text_default;   // kChoice, kText
  std::vector<std::string> choices;
  std::string unit;
  std::string doc;
  bool required = false;  // kText: the node cannot start without it
};

namespace param {
ParamSpec number(std::string name, double fallback, double min, double max, std::string unit,
                 std::string doc);
ParamSpec integer(std::string name, int fallback, int min, int max, std::string unit, std::string doc);
ParamSpec flag(std::string name, bool fallback, std::string doc);
ParamSpec choice(std::string name, std::string fallback, std::vector<std::string> choices, std::string doc);
ParamSpec text(std::string name, std::string fallback, std::string doc);
ParamSpec required(std::string name, std::string doc);
// ~urdf and ~config_dir, which the simulator, motion and task nodes all need (each says what
// it reads from them).
std::vector<ParamSpec> robotFiles(const std::string& urdf_use, const std::string& config_use);
// ~arm_action and ~gripper_action: the FollowJointTrajectory and GripperCommand servers'
// names, with their defaults (the simulator serves them, the task is their client); `role`
// says which.
std::vector<ParamSpec> actionNames(const std::string& role);
// The parts of a node's declarations, in order.
std::vector<ParamSpec> join(std::initializer_list<std::vector<ParamSpec>> parts);
}  // namespace param

// The declaration named `name`; throws std::logic_error when there is none.
const ParamSpec& findSpec(const std::vector<ParamSpec>& specs, const std::string& name);

// A number as the tables and log lines print it (shortest form, "0.2", "1000").
std::string formatNumber(double v);

// The README table: | parameter | type | default | range | unit | meaning |.
std::string markdownTable(const std::vector<ParamSpec>& specs);

}  // namespace vpp_ros
