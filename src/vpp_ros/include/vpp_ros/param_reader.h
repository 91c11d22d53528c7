// A node's private parameters read against their documented ranges. A value of the wrong
// type or out of range is refused: ROS_ERROR names the parameter, what it must be and
// the default used instead, and the node starts with that default. Private parameters
// the node does not have (typos, mostly) are named by warnUnknown().
#pragma once

#include <ros/node_handle.h>

#include <set>
#include <string>
#include <vector>

namespace vpp_ros {

class ParamReader {
 public:
  // `node` names the node in the log lines ("vpp_sim").
  ParamReader(const ros::NodeHandle& pnh, std::string node);

  // A number in [min, max] (NaN and infinities are out of range).
  double number(const std::string& name, double fallback, double min, double max);
  int integer(const std::string& name, int fallback, int min, int max);
  bool flag(const std::string& name, bool fallback);
  // One of `allowed`.
  std::string choice(const std::string& name, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  // Any string.
  std::string text(const std::string& name, const std::string& fallback);
  // A parameter read elsewhere (a required path, say): known, not unknown.
  void declare(const std::string& name) { known_.insert(name); }

  // Logs a warning per private parameter that is set but was never read or declared;
  // returns their names.
  std::vector<std::string> warnUnknown() const;
  int refused() const { return refused_; }

 private:
  template <class T>
  bool get(const std::string& name, T* value, const char* type);
  void refuse(const std::string& name, const std::string& must, const std::string& fallback);

  ros::NodeHandle pnh_;
  std::string node_;
  std::set<std::string> known_;
  int refused_ = 0;
};

}  // namespace vpp_ros
