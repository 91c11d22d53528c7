// Errors raised while reading the project's configuration files.
#pragma once

#include <stdexcept>
#include <string>

namespace vpp_world {

// Thrown for a missing file, a missing key or a value out of range; the message names
// the file and the key so a user can fix it without reading code.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace vpp_world
