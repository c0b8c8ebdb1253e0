#pragma once
#include <cstdint>

#include "contact/contact_law.hpp"
#include "contact/pair_contacts.hpp"
#include "core/vec3.hpp"

namespace hf {

// Position and radius of each slot in one aligned 32-byte record: the pair
// loop's scattered reads of a partner then touch one cache line, not two, and
// four of them transpose into lanes with whole-register loads.
struct alignas(32) PositionRadius {
  Vec3 x;
  double r;
};

// What one block of the pair loop reads and writes (see PairContacts).
struct PairForceArrays {
  const CandidatePair* pair;
  const PositionRadius* xr;
  const Vec3* v;
  const Vec3* w;
  const double* dashpot;
  Vec3* shear;
  std::uint8_t* spring_live;
  ForceSums* sums;           // per grain
  const std::uint32_t* crossing_slot;
  ForceSums* crossing_sums;  // per crossing pair, for its j
  double stamp;              // this force evaluation's, for the crossing slots it writes
  std::uint32_t* touching_list;  // scratch, one slot per pair
};

// Adds the contacts of pairs [p_begin, p_end), one block's, into the grains'
// sums (into j's only when j is not crossing; crossing pairs fill their slots
// instead) and returns how many touch. The law runs four
// contacts at a time where the CPU has AVX2, one at a time elsewhere; both
// give the same bits (see lanes.hpp).
std::size_t add_block_pair_forces(const ContactLaw& law, double dt, const PairForceArrays& a, std::uint32_t p_begin,
                                  std::uint32_t p_end);

// Whether this CPU can run the four-lane law, and whether add_block_pair_forces
// does; set_pair_forces_scalar(true) makes it run one lane (validation compares the two).
bool pair_forces_lanes4_available();
bool pair_forces_use_lanes4();
void set_pair_forces_scalar(bool force_scalar);

}  // namespace hf
