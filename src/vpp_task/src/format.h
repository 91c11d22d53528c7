// printf-style text of one or two numbers, for the sequence's messages (internal).
#pragma once

#include <cstdio>
#include <string>

namespace vpp_task::detail {

inline std::string format(const char* fmt, double a, double b = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace vpp_task::detail
