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

}  // namespace hf
