// Evaluation only: CSV fields of the benchmarks' rows.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace vpp_eval {

// A text field in double quotes, inner quotes doubled (RFC 4180).
inline std::string csvQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A CSV file whose columns are declared once: the header is written from them, and each
// row, its fields in that order, is checked against their count before it is written
// (flushed, so an interrupted benchmark keeps its rows).
class CsvTable {
 public:
  class Row {
   public:
    template <class T>
    Row& operator<<(const T& value) {
      std::ostringstream f;
      f << value;
      fields_.push_back(f.str());
      return *this;
    }
    // Flags and bytes (a message's bool is a uint8) as numbers, not characters.
    Row& operator<<(bool value) { return *this << static_cast<int>(value); }
    Row& operator<<(unsigned char value) { return *this << static_cast<int>(value); }
    Row& operator<<(signed char value) { return *this << static_cast<int>(value); }

   private:
    friend class CsvTable;
    std::vector<std::string> fields_;
  };

  CsvTable(const std::string& path, std::vector<std::string> columns)
      : out_(path), columns_(std::move(columns)) {
    for (size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << columns_[i];
    out_ << '\n';
    out_.flush();
  }
  // Throws std::logic_error when the row's field count is not the columns'.
  void write(const Row& row) {
    if (row.fields_.size() != columns_.size())
      throw std::logic_error("a CSV row of " + std::to_string(row.fields_.size()) + " fields for " +
                             std::to_string(columns_.size()) + " columns");
    for (size_t i = 0; i < row.fields_.size(); ++i) out_ << (i ? "," : "") << row.fields_[i];
    out_ << '\n';
    out_.flush();
  }
  bool good() const { return out_.good(); }

 private:
  std::ofstream out_;
  std::vector<std::string> columns_;
};

// The non-empty items of a comma-separated list (a node's list parameters).
inline std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace vpp_eval
