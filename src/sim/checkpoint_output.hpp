#pragma once
#include <string>

#include "io/run_file.hpp"
#include "sim/discharge_observer.hpp"
#include "sim/output_schedule.hpp"
#include "sim/run_checkpoint.hpp"

namespace hf {

// run.checkpoint.h5 every output.checkpoint_interval (not at 0 nor at the end), and at any
// step on request (SIGINT/SIGTERM). The checkpoint keeps what the pair list was built from,
// so taking one changes nothing in the run and resuming from it continues bit for bit. The
// run file is flushed first, so it holds everything up to the checkpoint's step.
class CheckpointOutput final : public DischargeObserver {
 public:
  CheckpointOutput(RunFileWriter& writer, std::string path, std::uint64_t stride, std::uint64_t end, RunCheckpoint meta)
      : writer_(writer), path_(std::move(path)), stride_(stride), end_(end), meta_(std::move(meta)) {}
  std::uint64_t next_step_after(std::uint64_t s) const override;
  bool due_at(std::uint64_t s) const override { return s > 0 && s % stride_ == 0 && s < end_; }
  void observe(std::uint64_t step, const Simulation& sim) override;

 private:
  RunFileWriter& writer_;
  std::string path_;
  std::uint64_t stride_, end_;
  RunCheckpoint meta_;  // config key, initial mass and grains; the step is set per checkpoint
};

}  // namespace hf
