#pragma once
// A 64-bit FNV-1a digest of what a file holds, fed field by field in a fixed order, so that the
// reader recomputes it from what it read and refuses a file whose bytes changed on disk. FNV-1a
// is not a cryptographic hash: it is here to catch torn writes and flipped bits, which it misses
// with probability 2^-64; it is also the fill key's hash, so existing keys stay as they are.
#include <cstdint>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace hf {

// A checksum as 16 hex digits, as messages show it.
inline std::string checksum_hex(std::uint64_t value) {
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << value;
  return os.str();
}

class ContentChecksum {
 public:
  void add_bytes(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h_ = (h_ ^ b[k]) * 1099511628211ull;
  }
  // Strings and arrays carry their length, so that moving bytes between two fields changes the sum.
  void add(const std::string& s) {
    add_length(s.size());
    add_bytes(s.data(), s.size());
  }
  void add(double v) { add_bytes(&v, sizeof v); }
  void add(std::uint64_t v) { add_bytes(&v, sizeof v); }
  template <class T>
  void add(const std::vector<T>& v) {
    add_length(v.size());
    add_bytes(v.data(), v.size() * sizeof(T));
  }
  template <class V>
  void add(const std::map<std::string, V>& m) {
    add_length(m.size());
    for (const auto& [k, v] : m) add(k), add(v);
  }
  // Values as float64, after their count: a writer of float32 or integer data and a reader that
  // lets HDF5 convert them to double sum them alike (run.h5's frames and in-situ rows).
  template <class T>
  void add_as_doubles(const T* v, std::size_t n) {
    add_length(n);
    for (std::size_t i = 0; i < n; ++i) add(static_cast<double>(v[i]));
  }
  // Bytes without a length prefix, as the fill key has always been made.
  void add_text(const std::string& s) { add_bytes(s.data(), s.size()); }

  std::uint64_t value() const { return h_; }
  std::string hex() const { return checksum_hex(h_); }

 private:
  void add_length(std::size_t n) { add(static_cast<std::uint64_t>(n)); }
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace hf
