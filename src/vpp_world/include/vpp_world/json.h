// The JSON the tools write (summaries, results): a string escaped as JSON requires, a
// number that stays valid JSON when it is not finite, and Json, a value built in one place
// and written once, its objects' keys in the order they were set.
#pragma once

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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

// A JSON value: null, a number, a flag, a string, an array or an object.
class Json {
 public:
  Json() : text_("null") {}
  Json(double x) : text_(jsonNumber(x)) {}              // NOLINT: a number is a value
  Json(int x) : text_(std::to_string(x)) {}             // NOLINT
  Json(long x) : text_(std::to_string(x)) {}            // NOLINT
  Json(unsigned x) : text_(std::to_string(x)) {}        // NOLINT
  Json(unsigned long x) : text_(std::to_string(x)) {}   // NOLINT
  Json(bool x) : text_(x ? "true" : "false") {}         // NOLINT
  Json(const std::string& s) : text_(jsonString(s)) {}  // NOLINT
  Json(const char* s) : text_(jsonString(s)) {}         // NOLINT
  static Json object() { return Json(Kind::kObject); }
  static Json array() { return Json(Kind::kArray); }
  template <class T>
  static Json arrayOf(const std::vector<T>& items) {
    Json a = array();
    for (const T& x : items) a.push(Json(x));
    return a;
  }
  // Sets `key` of an object (appended: keys keep their order).
  Json& set(const std::string& key, Json value) {
    members_.emplace_back(key, std::move(value));
    return *this;
  }
  // Appends to an array.
  Json& push(Json value) {
    members_.emplace_back(std::string(), std::move(value));
    return *this;
  }
  // The text, objects and arrays broken over lines `indent` spaces deep per level (0: one line).
  std::string dump(int indent = 2) const {
    std::string out;
    write(indent, 0, &out);
    return out + (indent > 0 ? "\n" : "");
  }

 private:
  enum class Kind { kScalar, kObject, kArray };
  explicit Json(Kind kind) : kind_(kind) {}
  void write(int indent, int depth, std::string* out) const {
    if (kind_ == Kind::kScalar) {
      *out += text_;
      return;
    }
    const bool object = kind_ == Kind::kObject;
    *out += object ? "{" : "[";
    const std::string pad = indent > 0 ? "\n" + std::string(indent * (depth + 1), ' ') : "";
    for (size_t i = 0; i < members_.size(); ++i) {
      *out += (i ? "," : "") + (pad.empty() && i ? std::string(" ") : pad);
      if (object) *out += jsonString(members_[i].first) + ": ";
      members_[i].second.write(indent, depth + 1, out);
    }
    if (!members_.empty() && indent > 0) *out += "\n" + std::string(indent * depth, ' ');
    *out += object ? "}" : "]";
  }

  Kind kind_ = Kind::kScalar;
  std::string text_;
  std::vector<std::pair<std::string, Json>> members_;
};

}  // namespace vpp_world
