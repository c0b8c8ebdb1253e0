#pragma once
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace hf {

// Text from an input file as a message may quote it: bytes outside printable ASCII as \xNN and
// at most `max_chars` of it, so that a binary file read as text gives a one-line message a
// terminal shows, not a screenful of control bytes.
inline std::string printable(std::string_view s, std::size_t max_chars = 40) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (k == max_chars) return out + "...";
    const unsigned char c = static_cast<unsigned char>(s[k]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace hf
