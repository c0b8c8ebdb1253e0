#pragma once
#include "io/run_file.hpp"
#include "sim/discharge_observer.hpp"
#include "sim/output_schedule.hpp"

namespace hf {

// The frames of run.h5 (positions, velocities, spins, coordination of every grain alive).
class FrameOutput final : public DischargeObserver {
 public:
  FrameOutput(RunFileWriter& writer, const FrameSchedule& schedule, double dt)
      : writer_(writer), schedule_(schedule), dt_(dt) {}
  std::uint64_t next_step_after(std::uint64_t s) const override { return schedule_.next_after(s); }
  bool due_at(std::uint64_t s) const override { return schedule_.at(s); }
  void observe(std::uint64_t step, const Simulation& sim) override;

 private:
  RunFileWriter& writer_;
  FrameSchedule schedule_;
  double dt_;
};

}  // namespace hf
