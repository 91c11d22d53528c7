// Reads a fuzzer's bytes as a stream of small decisions; past the end every read is 0, so
// any input, even empty, decodes to something.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace vpp_fuzz {

class FuzzInput {
 public:
  FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint16_t word() { return static_cast<uint16_t>(byte() | (byte() << 8)); }
  // Uniform in [lo, hi] from 16 bits.
  double range(double lo, double hi) { return lo + (hi - lo) * word() / 65535.0; }
  double rawDouble() {
    double d = 0;
    uint8_t b[sizeof(double)];
    for (auto& x : b) x = byte();
    std::memcpy(&d, b, sizeof(d));
    return d;
  }
  size_t remaining() const { return pos_ < size_ ? size_ - pos_ : 0; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace vpp_fuzz
