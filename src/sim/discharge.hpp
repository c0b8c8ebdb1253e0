#pragma once
#include <cstdint>

#include "sim/simulation.hpp"

namespace hf {

// What has passed the outlet plane z = 0: the grains alive below it plus those
// already removed below z = -hopper.removal_depth (the removed ones were below too).
struct DischargeCount {
  double grains_passed = 0;
  double mass_passed = 0;
  double grains_inside = 0;  // alive with z >= 0
  double mass_inside = 0;
};

DischargeCount count_discharge(const Simulation& sim);

}  // namespace hf
