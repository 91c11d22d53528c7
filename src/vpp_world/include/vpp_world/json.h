// The pieces of JSON the tools write by hand (summaries, results): a string escaped as JSON
// requires, a number that stays valid JSON when it is not finite.
#pragma once

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace vpp_world {

// `s` as a JSON string literal, quotes included: ", \ and control characters escaped.
inline std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// `x` as a JSON number, or null when it is NaN or infinite (JSON has neither).
inline std::string jsonNumber(double x) {
  if (!std::isfinite(x)) return "null";
  std::ostringstream o;
  o.precision(10);
  o << x;
  return o.str();
}

}  // namespace vpp_world
