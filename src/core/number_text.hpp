#pragma once
#include <cmath>
#include <sstream>
#include <string>

namespace hf {

// A number as messages and logs print it (stream default: 6 significant digits).
inline std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// A value read back from a file's text (run.h5's /config): the whole text a number, blanks after
// it allowed; NaN when it is not one ("9 D", "9\x01", "").
inline double whole_number(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    return text.find_first_not_of(" \t", used) == std::string::npos ? v : NAN;
  } catch (const std::exception&) {
    return NAN;
  }
}

}  // namespace hf
