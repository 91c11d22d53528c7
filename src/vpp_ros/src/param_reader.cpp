#include "vpp_ros/param_reader.h"

#include <ros/console.h>

#include <cmath>
#include <sstream>

namespace vpp_ros {

namespace {

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

ParamReader::ParamReader(const ros::NodeHandle& pnh, std::string node) : pnh_(pnh), node_(std::move(node)) {}

// False (and the default stays) when unset or, with an error, of another type.
template <class T>
bool ParamReader::get(const std::string& name, T* value, const char* type) {
  known_.insert(name);
  if (!pnh_.hasParam(name)) return false;
  T v;
  if (!pnh_.getParam(name, v)) {
    ++refused_;
    ROS_ERROR("%s: ~%s must be %s; using the default", node_.c_str(), name.c_str(), type);
    return false;
  }
  *value = v;
  return true;
}

void ParamReader::refuse(const std::string& name, const std::string& must, const std::string& fallback) {
  ++refused_;
  ROS_ERROR("%s: ~%s must be %s; using the default, %s", node_.c_str(), name.c_str(), must.c_str(),
            fallback.c_str());
}

double ParamReader::number(const std::string& name, double fallback, double min, double max) {
  double v = fallback;
  if (!get(name, &v, "a number")) return fallback;
  if (!(v >= min && v <= max)) {  // also NaN
    refuse(name, "in [" + str(min) + ", " + str(max) + "] (got " + str(v) + ")", str(fallback));
    return fallback;
  }
  return v;
}

int ParamReader::integer(const std::string& name, int fallback, int min, int max) {
  int v = fallback;
  if (!get(name, &v, "an integer")) return fallback;
  if (v < min || v > max) {
    refuse(name,
           "in [" + std::to_string(min) + ", " + std::to_string(max) + "] (got " + std::to_string(v) + ")",
           std::to_string(fallback));
    return fallback;
  }
  return v;
}

bool ParamReader::flag(const std::string& name, bool fallback) {
  bool v = fallback;
  return get(name, &v, "true or false") ? v : fallback;
}

std::string ParamReader::choice(const std::string& name, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
  std::string v = fallback;
  if (!get(name, &v, "a string")) return fallback;
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  refuse(name, "one of " + list + " (got '" + v + "')", fallback);
  return fallback;
}

std::string ParamReader::text(const std::string& name, const std::string& fallback) {
  std::string v = fallback;
  get(name, &v, "a string");
  return v;
}

std::vector<std::string> ParamReader::warnUnknown() const {
  std::vector<std::string> all, unknown;
  pnh_.getParamNames(all);
  const std::string prefix = pnh_.getNamespace() + "/";
  std::set<std::string> seen;
  for (const auto& full : all) {
    if (full.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = full.substr(prefix.size(), full.find('/', prefix.size()) - prefix.size());
    if (known_.count(name) || !seen.insert(name).second) continue;
    unknown.push_back(name);
  }
  if (!unknown.empty()) {
    std::string known;
    for (const auto& k : known_) known += (known.empty() ? "" : ", ") + k;
    for (const auto& u : unknown)
      ROS_WARN("%s: ~%s is not a parameter of this node (ignored; it has %s)", node_.c_str(), u.c_str(),
               known.c_str());
  }
  return unknown;
}

}  // namespace vpp_ros
