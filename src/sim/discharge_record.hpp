#pragma once
#include "io/run_file.hpp"
#include "sim/discharge_observer.hpp"
#include "sim/output_schedule.hpp"

namespace hf {

// /discharge of run.h5: grains and mass passed through the outlet, every output.discharge_interval.
class DischargeRecord final : public ScheduledObserver<StrideSchedule> {
 public:
  DischargeRecord(RunFileWriter& writer, const StrideSchedule& schedule, double dt)
      : ScheduledObserver(schedule), writer_(writer), dt_(dt) {}
  void observe(std::uint64_t step, const Simulation& sim) override;

 private:
  RunFileWriter& writer_;
  double dt_;
};

}  // namespace hf
