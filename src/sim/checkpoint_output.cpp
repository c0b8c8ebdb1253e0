#include "sim/checkpoint_output.hpp"

namespace hf {

std::uint64_t CheckpointOutput::next_step_after(std::uint64_t s) const {
  const std::uint64_t n = (s / stride_ + 1) * stride_;
  return n < end_ ? n : kNever;
}

void CheckpointOutput::observe(std::uint64_t step, const Simulation& sim) {
  writer_.flush();
  meta_.step = step;
  write_run_checkpoint(path_, sim, meta_);
}

}  // namespace hf
