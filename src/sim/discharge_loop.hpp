#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "sim/checkpoint_output.hpp"
#include "sim/discharge_observer.hpp"
#include "sim/simulation.hpp"

namespace hf {

struct DischargeLoopResult {
  std::uint64_t steps = 0;  // steps done in this invocation
  double wall_seconds = 0;
  double grain_steps = 0;
  bool interrupted = false;
};

// Advances `sim` from its step to `end`, stopping at every step some observer asks for and
// calling the observers due there in order, then the checkpoint. `observe_start`: also at the
// first step (a fresh discharge; a resumed one observed it before its checkpoint). When *stop
// is set, the outputs due at the current step are written, then a checkpoint, and the loop
// returns interrupted. `progress(step, steps_per_second)` at most four times a second.
DischargeLoopResult run_discharge_loop(Simulation& sim, std::uint64_t end, const std::vector<DischargeObserver*>& outputs,
                                       CheckpointOutput& checkpoints, bool observe_start,
                                       const std::atomic<bool>* stop,
                                       const std::function<void(std::uint64_t, double)>& progress);

}  // namespace hf
