// Command-line options of the project's tools: `--name value` pairs, some required.
#pragma once

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace vpp_world {

class ToolArgs {
 public:
  ToolArgs(int argc, char** argv) {
    for (int i = 1; i + 1 < argc; i += 2) values_[argv[i]] = argv[i + 1];
  }
  // False, after printing `usage` to stderr, when one of `names` is missing.
  bool require(const std::vector<std::string>& names, const char* usage) const {
    for (const auto& n : names) {
      if (!values_.count(n)) {
        std::fprintf(stderr, "usage: %s\n", usage);
        return false;
      }
    }
    return true;
  }
  std::string get(const std::string& name, const std::string& fallback = "") const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  // The option as a whole number >= 0 (`fallback` when it is not given); a
  // std::invalid_argument naming the option for anything else ("12x", "-1", "").
  long count(const std::string& name, const std::string& fallback) const {
    const std::string text = get(name, fallback);
    size_t used = 0;
    long v = -1;
    try {
      v = std::stol(text, &used);
    } catch (const std::exception&) {
    }
    if (used != text.size() || v < 0)
      throw std::invalid_argument(name + " must be a whole number >= 0, not '" + text + "'");
    return v;
  }
  // The option as a finite number, or a std::invalid_argument naming it.
  double number(const std::string& name, const std::string& fallback) const {
    const std::string text = get(name, fallback);
    size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
    }
    if (used != text.size() || !std::isfinite(v))
      throw std::invalid_argument(name + " must be a number, not '" + text + "'");
    return v;
  }

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace vpp_world
