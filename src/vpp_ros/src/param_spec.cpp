#include "vpp_ros/param_spec.h"

#include <sstream>
#include <stdexcept>

namespace vpp_ros {

namespace param {

ParamSpec number(std::string name, double fallback, double min, double max, std::string unit,
                 std::string doc) {
  ParamSpec s;
  s.name = std::move(name), s.type = ParamType::kNumber, s.number_default = fallback;
  s.min = min, s.max = max, s.unit = std::move(unit), s.doc = std::move(doc);
  return s;
}

ParamSpec integer(std::string name, int fallback, int min, int max, std::string unit, std::string doc) {
  ParamSpec s = number(std::move(name), fallback, min, max, std::move(unit), std::move(doc));
  s.type = ParamType::kInteger;
  return s;
}

ParamSpec flag(std::string name, bool fallback, std::string doc) {
  ParamSpec s;
  s.name = std::move(name), s.type = ParamType::kFlag, s.number_default = fallback ? 1 : 0;
  s.doc = std::move(doc);
  return s;
}

ParamSpec choice(std::string name, std::string fallback, std::vector<std::string> choices, std::string doc) {
  ParamSpec s;
  s.name = std::move(name), s.type = ParamType::kChoice, s.text_default = std::move(fallback);
  s.choices = std::move(choices), s.doc = std::move(doc);
  return s;
}

ParamSpec text(std::string name, std::string fallback, std::string doc) {
  ParamSpec s;
  s.name = std::move(name), s.type = ParamType::kText, s.text_default = std::move(fallback);
  s.doc = std::move(doc);
  return s;
}

ParamSpec required(std::string name, std::string doc) {
  ParamSpec s = text(std::move(name), "", std::move(doc));
  s.required = true;
  return s;
}

std::vector<ParamSpec> robotFiles(const std::string& urdf_use, const std::string& config_use) {
  return {required("urdf", "the robot's URDF file (" + urdf_use + ")"),
          required("config_dir", "the project's config/ (" + config_use + ")")};
}

std::vector<ParamSpec> actionNames(const std::string& role) {
  return {text("arm_action", "arm_controller/follow_joint_trajectory",
               "the arm's FollowJointTrajectory server (" + role + ")"),
          text("gripper_action", "gripper_controller/gripper_cmd",
               "the gripper's GripperCommand server (" + role + ")")};
}

std::vector<ParamSpec> join(std::initializer_list<std::vector<ParamSpec>> parts) {
  std::vector<ParamSpec> all;
  for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

}  // namespace param

const ParamSpec& findSpec(const std::vector<ParamSpec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return s;
  throw std::logic_error("no declared parameter ~" + name);
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

namespace {

std::string typeName(const ParamSpec& s) {
  switch (s.type) {
    case ParamType::kNumber:
      return "double";
    case ParamType::kInteger:
      return "int";
    case ParamType::kFlag:
      return "bool";
    default:
      return "string";
  }
}

std::string defaultText(const ParamSpec& s) {
  if (s.required) return "(required)";
  switch (s.type) {
    case ParamType::kNumber:
    case ParamType::kInteger:
      return formatNumber(s.number_default);
    case ParamType::kFlag:
      return s.number_default != 0 ? "true" : "false";
    default:
      return s.text_default.empty() ? "\"\"" : "`" + s.text_default + "`";
  }
}

std::string rangeText(const ParamSpec& s) {
  if (s.type == ParamType::kNumber || s.type == ParamType::kInteger)
    return "[" + formatNumber(s.min) + ", " + formatNumber(s.max) + "]";
  if (s.type == ParamType::kChoice) {
    std::string r;
    for (const auto& c : s.choices) r += (r.empty() ? "" : ", ") + ("`" + c + "`");
    return r;
  }
  return "";
}

}  // namespace

std::string markdownTable(const std::vector<ParamSpec>& specs) {
  std::string t = "| parameter | type | default | range | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& s : specs)
    t += "| `~" + s.name + "` | " + typeName(s) + " | " + defaultText(s) + " | " + rangeText(s) + " | " +
         s.unit + " | " + s.doc + " |\n";
  return t;
}

}  // namespace vpp_ros
