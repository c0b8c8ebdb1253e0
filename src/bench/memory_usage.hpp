#pragma once
#include <cstddef>

namespace hf::bench {

// The process's peak resident set so far (getrusage's ru_maxrss), in bytes:
// everything it ever held at once, packing generation and copies included.
std::size_t peak_rss_bytes();

// What is resident now (/proc/self/statm), in bytes; 0 where that is unreadable.
std::size_t current_rss_bytes();

}  // namespace hf::bench
