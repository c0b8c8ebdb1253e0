#pragma once
#include <cstdint>

namespace hf {

// Output schedules as steps (time = step * dt exactly, no accumulated round-off). Each is a
// function of the step alone (see discharge_observer.hpp).

// Every `stride` steps from 0, and at `end`.
struct StrideSchedule {
  std::uint64_t stride = 1, end = 0;
  bool at(std::uint64_t s) const { return s % stride == 0 || s == end; }
  std::uint64_t next_after(std::uint64_t s) const;
};

// Every `fine` steps from window_start up to window_end (the observation window).
struct WindowSchedule {
  std::uint64_t fine = 1, window_start = 0, window_end = 0;
  bool at(std::uint64_t s) const { return s >= window_start && s <= window_end && (s - window_start) % fine == 0; }
  std::uint64_t next_after(std::uint64_t s) const;  // DischargeObserver::kNever past the window
};

// Frames: at multiples of `coarse`, and in the window every `window.fine` instead when
// `fine_in_window` (a run with in-situ sampling keeps only the coarse ones, unless asked).
struct FrameSchedule {
  WindowSchedule window;
  std::uint64_t coarse = 1;
  bool fine_in_window = true;
  bool at(std::uint64_t s) const;
  std::uint64_t next_after(std::uint64_t s) const;
};

}  // namespace hf
