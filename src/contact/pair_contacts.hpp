#pragma once
#include <cstdint>
#include <vector>

#include "broadphase/broadphase.hpp"
#include "core/vec3.hpp"
#include "walls/wall.hpp"

namespace hf {

// The flat pair array walked every step between rebuilds, sorted by (i, j).
// Per pair: the tangential spring (history) and this step's results, written
// by the pair loop and gathered per grain, so no two threads write one grain.
struct PairContacts {
  std::vector<CandidatePair> pair;
  std::vector<Vec3> shear;          // tangential spring elongation, 0 when apart
  std::vector<double> dashpot;      // c_n = 2 gamma sqrt(m_eff k_n), fixed per pair between rebuilds
  // This step's results (zeros for pairs apart).
  std::vector<Vec3> force;          // on i; j gets -force
  std::vector<Vec3> torque_per_arm; // -(n x F_t): torque on i is r_i times it, on j r_j times it
  std::vector<std::uint8_t> touching;

  // Incidence: the pairs where grain g is i are [first_as_i[g], first_as_i[g+1]);
  // those where it is j are as_j_pair[as_j_offset[g] .. as_j_offset[g+1]).
  std::vector<std::uint32_t> first_as_i;
  std::vector<std::uint32_t> as_j_offset;
  std::vector<std::uint32_t> as_j_pair;

  std::size_t size() const { return pair.size(); }
  // Sizes the per-pair arrays (shear zeroed) and builds the incidence for n grains.
  void reset(std::vector<CandidatePair> sorted_pairs, std::size_t n_grains);
};

// One wall's candidates with their touches and springs, indexed
// k * kMaxWallTouches + t for candidate k's touch t.
struct WallContacts {
  WallCandidates candidates;
  std::vector<WallTouch> touches;
  std::vector<std::uint8_t> count;
  std::vector<Vec3> shear;
  void reset_sizes();  // after candidates changed: shear zeroed
};

}  // namespace hf
