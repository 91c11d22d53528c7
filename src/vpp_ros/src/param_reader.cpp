#include "vpp_ros/param_reader.h"

#include <ros/console.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace vpp_ros {

ParamReader::ParamReader(const ros::NodeHandle& pnh, std::string node, std::vector<ParamSpec> specs)
    : pnh_(pnh), node_(std::move(node)), specs_(std::move(specs)) {}

const ParamSpec& ParamReader::spec(const std::string& name, ParamType type) const {
  const ParamSpec& s = findSpec(specs_, name);
  if (s.type != type) throw std::logic_error(node_ + ": ~" + name + " is declared with another type");
  return s;
}

// False (and the default stays) when unset or, with an error, of another type.
template <class T>
bool ParamReader::get(const std::string& name, T* value, const char* type) {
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

double ParamReader::number(const std::string& name) {
  const ParamSpec& s = spec(name, ParamType::kNumber);
  double v = s.number_default;
  if (!get(name, &v, "a number")) return s.number_default;
  if (!(v >= s.min && v <= s.max)) {  // also NaN
    refuse(name,
           "in [" + formatNumber(s.min) + ", " + formatNumber(s.max) + "] (got " + formatNumber(v) + ")",
           formatNumber(s.number_default));
    return s.number_default;
  }
  return v;
}

int ParamReader::integer(const std::string& name) {
  const ParamSpec& s = spec(name, ParamType::kInteger);
  const int fallback = static_cast<int>(s.number_default);
  int v = fallback;
  if (!get(name, &v, "an integer")) return fallback;
  if (v < s.min || v > s.max) {
    refuse(name,
           "in [" + formatNumber(s.min) + ", " + formatNumber(s.max) + "] (got " + std::to_string(v) + ")",
           std::to_string(fallback));
    return fallback;
  }
  return v;
}

bool ParamReader::flag(const std::string& name) {
  const bool fallback = spec(name, ParamType::kFlag).number_default != 0;
  bool v = fallback;
  return get(name, &v, "true or false") ? v : fallback;
}

std::string ParamReader::choice(const std::string& name) {
  const ParamSpec& s = spec(name, ParamType::kChoice);
  std::string v = s.text_default;
  if (!get(name, &v, "a string")) return s.text_default;
  for (const auto& a : s.choices)
    if (v == a) return v;
  std::string list;
  for (const auto& a : s.choices) list += (list.empty() ? "" : ", ") + a;
  refuse(name, "one of " + list + " (got '" + v + "')", s.text_default);
  return s.text_default;
}

std::string ParamReader::text(const std::string& name) {
  const ParamSpec& s = spec(name, ParamType::kText);
  std::string v = s.text_default;
  get(name, &v, "a string");
  return v;
}

std::string ParamReader::required(const std::string& name) {
  const ParamSpec& s = spec(name, ParamType::kText);
  std::string value;
  if (pnh_.getParam(name, value) && !value.empty()) return value;
  throw std::runtime_error("set ~" + name + " (" + s.doc + ")");
}

std::vector<std::string> ParamReader::warnUnknown() const {
  std::vector<std::string> all, unknown;
  pnh_.getParamNames(all);
  const std::string prefix = pnh_.getNamespace() + "/";
  std::set<std::string> known, seen;
  for (const auto& s : specs_) known.insert(s.name);
  for (const auto& full : all) {
    if (full.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = full.substr(prefix.size(), full.find('/', prefix.size()) - prefix.size());
    if (known.count(name) || !seen.insert(name).second) continue;
    unknown.push_back(name);
  }
  if (!unknown.empty()) {
    std::string names;
    for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
    for (const auto& u : unknown)
      ROS_WARN("%s: ~%s is not a parameter of this node (ignored; it has %s)", node_.c_str(), u.c_str(),
               names.c_str());
  }
  return unknown;
}

}  // namespace vpp_ros
