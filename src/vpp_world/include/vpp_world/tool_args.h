// Command-line options of the project's tools: `--name value` pairs, some required.
#pragma once

#include <cstdio>
#include <map>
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

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace vpp_world
