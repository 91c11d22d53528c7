// Small checked accessors over yaml-cpp: every failure becomes a ConfigError that names
// the file and the key, e.g. "config/cube.yaml: 'edge' must be > 0 (got -1)".
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <string>
#include <vector>

#include "vpp_world/config_error.h"

namespace vpp_world {

class YamlReader {
 public:
  // Loads `path`; throws ConfigError if it is missing or not valid YAML.
  explicit YamlReader(const std::string& path);
  YamlReader(const std::string& path, const YAML::Node& node, const std::string& prefix);

  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  YamlReader child(const std::string& key) const;  // key must exist
  std::vector<YamlReader> sequence(const std::string& key) const;
  std::vector<std::string> keys() const;  // keys of a map node

  double number(const std::string& key) const;
  double positive(const std::string& key) const;
  int integer(const std::string& key, int min_value, int max_value) const;
  std::string text(const std::string& key) const;
  std::vector<double> numbers(const std::string& key, size_t n) const;
  std::vector<double> numbers(const std::string& key) const;  // any non-empty length
  // A non-empty list of lists of n numbers each ([[x, y], ...]).
  std::vector<std::vector<double>> lists(const std::string& key, size_t n) const;
  template <size_t N>
  std::array<double, N> fixed(const std::string& key) const {
    std::array<double, N> out{};
    const std::vector<double> v = numbers(key, N);
    for (size_t i = 0; i < N; ++i) out[i] = v[i];
    return out;
  }
  // RGBA in 0..1.
  std::array<double, 4> rgba(const std::string& key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& why) const;

 private:
  YAML::Node get(const std::string& key) const;
  std::string path_;
  YAML::Node node_;
  std::string prefix_;  // "obstacles[2]." for nested nodes
};

}  // namespace vpp_world
