#include "sim/discharge.hpp"

#include <algorithm>

namespace hf {

DischargeCount count_discharge(const Simulation& sim) {
  const Particles& g = sim.grains();
  DischargeCount c;
  c.grains_passed = static_cast<double>(sim.removed_ids().size());
  c.mass_passed = sim.removed_mass();
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.position[k].z() < 0) {
      c.grains_passed += 1;
      c.mass_passed += g.mass[k];
    } else {
      c.grains_inside += 1;
      c.mass_inside += g.mass[k];
    }
  return c;
}

bool OutputSchedule::frame_at(std::uint64_t s) const {
  if (s >= window_start && s <= window_end) return (s - window_start) % fine == 0;
  return s % coarse == 0;
}

std::uint64_t OutputSchedule::next_event(std::uint64_t s) const {
  auto next_multiple = [](std::uint64_t s0, std::uint64_t stride) { return (s0 / stride + 1) * stride; };
  std::uint64_t best = end;
  best = std::min(best, next_multiple(s, discharge));
  best = std::min(best, next_multiple(s, checkpoint));
  // Coarse frames outside the window.
  std::uint64_t c = next_multiple(s, coarse);
  if (c >= window_start && c <= window_end) c = next_multiple(window_end, coarse);
  best = std::min(best, c);
  // Fine frames inside it.
  if (s < window_start)
    best = std::min(best, window_start);
  else if (s < window_end)
    best = std::min(best, std::min(window_end, window_start + ((s - window_start) / fine + 1) * fine));
  return std::max(best, s + 1);
}

}  // namespace hf
