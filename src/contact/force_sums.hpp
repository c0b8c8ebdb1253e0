#pragma once
#include <bit>
#include <cstdint>

namespace hf {

// What the pair loop adds up for one grain: the force in f[0..2] and the number
// of touching pairs in f[3] (exact as a double), the torque in t[0..2] (t[3]
// stays 0). One aligned cache line, so that a contact adds into each of its
// grains with two whole-register adds instead of seven scalar ones.
//
// A crossing pair's slot holds what its j is owed in the same layout: the force
// on j, a count of 1, in t[0..2] the torque per unit lever arm (j multiplies it
// by its own radius when it gathers the slot), and in t[3] the stamp of the
// force evaluation that wrote it. A slot with an older stamp belongs to a pair
// that is apart and counts for nothing, so no pass has to clear the slots.
struct alignas(64) ForceSums {
  double f[4];
  double t[4];
};

// Adds a crossing slot into j's sums (torque times j's radius r) when its stamp
// is `stamp`, and +0 otherwise: whether a pair touches is a coin toss, better
// kept off a branch. A stale slot may hold any old finite value.
inline void add_crossing_slot(ForceSums& s, const ForceSums& slot, double stamp, double r) {
  const std::uint64_t keep = -static_cast<std::uint64_t>(slot.t[3] == stamp);
  auto masked = [keep](double v) { return std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) & keep); };
  for (int c = 0; c < 4; ++c) s.f[c] += masked(slot.f[c]);
  for (int c = 0; c < 3; ++c) s.t[c] += masked(r * slot.t[c]);
}

inline std::uint16_t touching_count(const ForceSums& s) { return static_cast<std::uint16_t>(s.f[3]); }

}  // namespace hf
