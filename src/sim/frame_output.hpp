#pragma once
#include "io/run_file.hpp"
#include "sim/discharge_observer.hpp"
#include "sim/output_schedule.hpp"

namespace hf {

// The frames of run.h5 (positions, velocities, spins, coordination of every grain alive).
class FrameOutput final : public ScheduledObserver<FrameSchedule> {
 public:
  FrameOutput(RunFileWriter& writer, const FrameSchedule& schedule, double dt)
      : ScheduledObserver(schedule), writer_(writer), dt_(dt) {}
  void observe(std::uint64_t step, const Simulation& sim) override;

 private:
  RunFileWriter& writer_;
  double dt_;
};

}  // namespace hf
