#include "vpp_world/yaml_reader.h"

#include <cmath>
#include <sstream>

namespace vpp_world {

YamlReader::YamlReader(const std::string& path) : path_(path) {
  try {
    node_ = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
  if (!node_.IsMap()) throw ConfigError(path + ": expected a map at the top level");
}

YamlReader::YamlReader(const std::string& path, const YAML::Node& node, const std::string& prefix)
    : path_(path), node_(node), prefix_(prefix) {}

void YamlReader::fail(const std::string& key, const std::string& why) const {
  throw ConfigError(path_ + ": '" + prefix_ + key + "' " + why);
}

bool YamlReader::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlReader::get(const std::string& key) const {
  if (!has(key)) fail(key, "is missing");
  return node_[key];
}

YamlReader YamlReader::child(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsMap()) fail(key, "must be a map");
  return YamlReader(path_, n, prefix_ + key + ".");
}

std::vector<YamlReader> YamlReader::sequence(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "must be a list");
  std::vector<YamlReader> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) fail(key, "must be a list of maps");
    out.emplace_back(path_, n[i], prefix_ + key + "[" + std::to_string(i) + "].");
  }
  return out;
}

std::vector<std::string> YamlReader::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

double YamlReader::number(const std::string& key) const {
  YAML::Node n = get(key);
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a number");
  }
  if (!std::isfinite(v)) fail(key, "must be finite");
  return v;
}

double YamlReader::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) {
    std::ostringstream s;
    s << "must be > 0 (got " << v << ")";
    fail(key, s.str());
  }
  return v;
}

int YamlReader::integer(const std::string& key, int min_value, int max_value) const {
  YAML::Node n = get(key);
  int v = 0;
  try {
    v = n.as<int>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a whole number");
  }
  if (v < min_value || v > max_value) {
    fail(key, "must be in " + std::to_string(min_value) + ".." + std::to_string(max_value) + " (got " +
                  std::to_string(v) + ")");
  }
  return v;
}

std::string YamlReader::text(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, "must be a string");
  return n.as<std::string>();
}

std::vector<double> YamlReader::numbers(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsSequence() || n.size() == 0) fail(key, "must be a non-empty list of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) {
    double v = 0;
    try {
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a list of numbers");
    }
    if (!std::isfinite(v)) fail(key, "must hold finite numbers");
    out.push_back(v);
  }
  return out;
}

std::vector<double> YamlReader::numbers(const std::string& key, size_t n) const {
  std::vector<double> out = numbers(key);
  if (out.size() != n) {
    fail(key, "must have " + std::to_string(n) + " numbers (got " + std::to_string(out.size()) + ")");
  }
  return out;
}

std::vector<std::vector<double>> YamlReader::lists(const std::string& key, size_t n) const {
  YAML::Node node = get(key);
  if (!node.IsSequence() || node.size() == 0) fail(key, "must be a non-empty list of lists");
  std::vector<std::vector<double>> out;
  for (size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsSequence() || node[i].size() != n)
      fail(key, "item " + std::to_string(i) + " must be a list of " + std::to_string(n) + " numbers");
    out.emplace_back();
    for (size_t k = 0; k < n; ++k) {
      double v = 0;
      try {
        v = node[i][k].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, "item " + std::to_string(i) + " must hold numbers");
      }
      if (!std::isfinite(v)) fail(key, "must hold finite numbers");
      out.back().push_back(v);
    }
  }
  return out;
}

std::array<double, 4> YamlReader::rgba(const std::string& key) const {
  std::array<double, 4> c = fixed<4>(key);
  for (double x : c) {
    if (x < 0 || x > 1) fail(key, "must hold colour values in 0..1");
  }
  return c;
}

}  // namespace vpp_world
