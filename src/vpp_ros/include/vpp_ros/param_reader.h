// A node's private parameters read against their declarations (param_spec.h). A value of
// the wrong type or out of range is refused: ROS_ERROR names the parameter, what it must be
// and the default used instead, and the node starts with that default. Private parameters
// the node does not declare (typos, mostly) are named by warnUnknown(). Reading a name that
// is not declared, or as another type, is a programming error (std::logic_error).
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "vpp_ros/param_spec.h"

namespace vpp_ros {

class ParamReader {
 public:
  // `node` names the node in the log lines ("vpp_sim").
  ParamReader(const ros::NodeHandle& pnh, std::string node, std::vector<ParamSpec> specs);

  double number(const std::string& name);
  int integer(const std::string& name);
  bool flag(const std::string& name);
  std::string choice(const std::string& name);
  std::string text(const std::string& name);
  // A required string; unset, empty or not a string: std::runtime_error("set ~name (doc)").
  std::string required(const std::string& name);

  // Logs a warning per private parameter that is set but not declared; returns their names.
  std::vector<std::string> warnUnknown() const;
  int refused() const { return refused_; }

 private:
  const ParamSpec& spec(const std::string& name, ParamType type) const;
  template <class T>
  bool get(const std::string& name, T* value, const char* type);
  void refuse(const std::string& name, const std::string& must, const std::string& fallback);

  ros::NodeHandle pnh_;
  std::string node_;
  std::vector<ParamSpec> specs_;
  int refused_ = 0;
};

}  // namespace vpp_ros
