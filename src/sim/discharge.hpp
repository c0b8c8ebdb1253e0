#pragma once
#include <cstdint>

#include "sim/simulation.hpp"

namespace hf {

// What has passed the outlet plane z = 0: the grains alive below it plus those
// already removed below z = -hopper.removal_depth (the removed ones were below too).
struct DischargeCount {
  double grains_passed = 0;
  double mass_passed = 0;
  double grains_inside = 0;  // alive with z >= 0
  double mass_inside = 0;
};

DischargeCount count_discharge(const Simulation& sim);

// The output schedule as steps (time = step * dt exactly, no accumulated round-off):
// frames every `fine` steps in [window_start, window_end] and at multiples of `coarse`
// elsewhere; discharge records and checkpoints at multiples of their strides from 0.
// A function of the step alone, so a checkpoint's step is the schedule's whole state.
struct OutputSchedule {
  std::uint64_t fine = 1, coarse = 1, window_start = 0, window_end = 0, discharge = 1, checkpoint = 1, end = 0;
  bool frame_at(std::uint64_t step) const;
  bool discharge_at(std::uint64_t step) const { return step % discharge == 0 || step == end; }
  bool checkpoint_at(std::uint64_t step) const { return step > 0 && step % checkpoint == 0 && step < end; }
  // The first step > s with any event (capped at end).
  std::uint64_t next_event(std::uint64_t s) const;
};

}  // namespace hf
