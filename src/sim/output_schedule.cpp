#include "sim/output_schedule.hpp"

#include <algorithm>

#include "sim/discharge_observer.hpp"

namespace hf {
namespace {
std::uint64_t next_multiple(std::uint64_t s, std::uint64_t stride) { return (s / stride + 1) * stride; }
}  // namespace

std::uint64_t StrideSchedule::next_after(std::uint64_t s) const {
  return s < end ? std::min(next_multiple(s, stride), end) : next_multiple(s, stride);
}

std::uint64_t WindowSchedule::next_after(std::uint64_t s) const {
  if (s < window_start) return window_start;
  const std::uint64_t n = window_start + ((s - window_start) / fine + 1) * fine;
  return n <= window_end ? n : DischargeObserver::kNever;
}

bool FrameSchedule::at(std::uint64_t s) const {
  if (fine_in_window && s >= window.window_start && s <= window.window_end) return window.at(s);
  return s % coarse == 0;
}

std::uint64_t FrameSchedule::next_after(std::uint64_t s) const {
  std::uint64_t c = next_multiple(s, coarse);
  if (!fine_in_window) return c;
  if (c >= window.window_start && c <= window.window_end) c = next_multiple(window.window_end, coarse);
  return std::min(c, window.next_after(s));
}

}  // namespace hf
