#pragma once
#include <cstdint>
#include <stdexcept>

#include "sim/simulation.hpp"

namespace hf::validate {

// Slot of the grain with this id (slots move at re-ordering; ids do not).
inline std::size_t slot_of(const Simulation& sim, std::uint32_t id) {
  const auto& ids = sim.grains().id;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == id) return k;
  throw std::logic_error("validation probe: grain id not found");
}

// The three samples around a maximum refined by the vertex of their parabola:
// samples at t - dt, t, t + dt; returns the peak value (error O(dt^3)).
inline double parabolic_peak(double before, double at, double after) {
  const double curv = before - 2 * at + after;
  if (!(curv < 0)) return at;
  return at - (before - after) * (before - after) / (8 * curv);
}

}  // namespace hf::validate
