// Evaluation only: CSV fields of the benchmarks' rows.
#pragma once

#include <string>

namespace vpp_eval {

// A text field in double quotes, inner quotes doubled (RFC 4180).
inline std::string csvQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace vpp_eval
