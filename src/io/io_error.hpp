#pragma once
#include <stdexcept>

namespace hf {

// A file could not be read or written; the message names the file and what went wrong
// (for a bad record: the line and field).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hf
