// Evaluation only: CSV fields of the benchmarks' rows.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace vpp_eval {

// A text field in double quotes, inner quotes doubled (RFC 4180).
inline std::string csvQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The non-empty items of a comma-separated list (a node's list parameters).
inline std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace vpp_eval
