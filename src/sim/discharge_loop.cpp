#include "sim/discharge_loop.hpp"

#include <algorithm>
#include <chrono>

namespace hf {

DischargeLoopResult run_discharge_loop(Simulation& sim, std::uint64_t end, const std::vector<DischargeObserver*>& outputs,
                                       CheckpointOutput& checkpoints, bool observe_start,
                                       const std::atomic<bool>* stop,
                                       const std::function<void(std::uint64_t, double)>& progress) {
  auto observe_outputs = [&](std::uint64_t s) {
    for (DischargeObserver* o : outputs)
      if (o->due_at(s)) o->observe(s, sim);
  };
  auto next_after = [&](std::uint64_t s) {
    std::uint64_t n = std::min(end, checkpoints.next_step_after(s));
    for (const DischargeObserver* o : outputs) n = std::min(n, o->next_step_after(s));
    return std::max(n, s + 1);
  };

  DischargeLoopResult r;
  const std::uint64_t first = sim.step_count();
  std::uint64_t s = first;
  if (observe_start) observe_outputs(s);
  const auto t0 = std::chrono::steady_clock::now();
  // The first report comes with the first chunk, so that a short or stopped discharge is seen.
  auto last_report = t0 - std::chrono::seconds(1);
  constexpr std::uint64_t kChunk = 200;  // steps between looks at the stop flag and the clock
  while (s < end) {
    const std::uint64_t next = next_after(s);
    while (s < next) {
      const std::uint64_t n = std::min(kChunk, next - s);
      r.grain_steps += static_cast<double>(n) * static_cast<double>(sim.grains().size());
      sim.advance(n);
      s += n;
      if (stop && stop->load()) break;
      const auto now = std::chrono::steady_clock::now();
      if (progress && std::chrono::duration<double>(now - last_report).count() > 0.25) {
        last_report = now;
        const double wall = std::chrono::duration<double>(now - t0).count();
        progress(s, static_cast<double>(s - first) / wall);
      }
    }
    if (stop && stop->load() && s < end) {
      if (s == next) observe_outputs(s);
      checkpoints.observe(s, sim);
      r.interrupted = true;
      break;
    }
    observe_outputs(s);
    if (checkpoints.due_at(s)) checkpoints.observe(s, sim);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = s - first;
  return r;
}

}  // namespace hf
