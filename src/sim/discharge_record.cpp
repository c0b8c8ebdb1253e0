#include "sim/discharge_record.hpp"

#include "sim/discharge.hpp"

namespace hf {

void DischargeRecord::observe(std::uint64_t step, const Simulation& sim) {
  const DischargeCount dc = count_discharge(sim);
  writer_.append_discharge(static_cast<double>(step) * dt_, dc.grains_passed, dc.mass_passed);
}

}  // namespace hf
