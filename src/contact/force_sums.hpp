#pragma once
#include <cstdint>

namespace hf {

// What the pair loop adds up for one grain: the force in f[0..2] and the number
// of touching pairs in f[3] (exact as a double), the torque in t[0..2] (t[3]
// stays 0). One aligned cache line, so that a contact adds into each of its
// grains with two whole-register adds instead of seven scalar ones.
//
// A crossing pair's slot holds what its j is owed in the same layout: the force
// on j, a count of 1, and in t the torque per unit lever arm (j multiplies it by
// its own radius when it gathers the slot).
struct alignas(64) ForceSums {
  double f[4];
  double t[4];
};

inline std::uint16_t touching_count(const ForceSums& s) { return static_cast<std::uint16_t>(s.f[3]); }

}  // namespace hf
