#pragma once
#include "io/run_file.hpp"
#include "sim/discharge_observer.hpp"
#include "sim/output_schedule.hpp"

namespace hf {

// /discharge of run.h5: grains and mass passed through the outlet, every output.discharge_interval.
class DischargeRecord final : public DischargeObserver {
 public:
  DischargeRecord(RunFileWriter& writer, const StrideSchedule& schedule, double dt)
      : writer_(writer), schedule_(schedule), dt_(dt) {}
  std::uint64_t next_step_after(std::uint64_t s) const override { return schedule_.next_after(s); }
  bool due_at(std::uint64_t s) const override { return schedule_.at(s); }
  void observe(std::uint64_t step, const Simulation& sim) override;

 private:
  RunFileWriter& writer_;
  StrideSchedule schedule_;
  double dt_;
};

}  // namespace hf
