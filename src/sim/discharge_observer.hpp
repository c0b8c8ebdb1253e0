#pragma once
#include <cstdint>
#include <limits>

#include "sim/simulation.hpp"

namespace hf {

// What watches the discharge at steps of its own choosing: the frames, the discharge record,
// the in-situ Eulerian sampler, the checkpoints. The loop (discharge_loop.hpp) advances to the
// earliest step any observer asks for, then calls every observer due there, in the order they
// were given: outputs first, the checkpoint last, so a checkpoint holds what was written at its
// step. An observer's schedule is a function of the step alone, so a checkpoint's step is the
// whole state of every schedule and a resumed run observes exactly the steps the uninterrupted
// one would.
class DischargeObserver {
 public:
  static constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
  virtual ~DischargeObserver() = default;
  virtual std::uint64_t next_step_after(std::uint64_t step) const = 0;  // kNever: none
  virtual bool due_at(std::uint64_t step) const = 0;
  virtual void observe(std::uint64_t step, const Simulation& sim) = 0;
};

// An observer whose steps are those of a schedule (output_schedule.hpp: at(s), next_after(s)).
template <class Schedule>
class ScheduledObserver : public DischargeObserver {
 public:
  explicit ScheduledObserver(const Schedule& schedule) : schedule_(schedule) {}
  std::uint64_t next_step_after(std::uint64_t s) const override { return schedule_.next_after(s); }
  bool due_at(std::uint64_t s) const override { return schedule_.at(s); }

 private:
  Schedule schedule_;
};

}  // namespace hf
