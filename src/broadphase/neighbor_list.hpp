#pragma once
#include <memory>
#include <vector>

#include "broadphase/broadphase.hpp"
#include "core/particles.hpp"

namespace hf {

// Verlet neighbour list over a broadphase: at a rebuild, every pair closer
// than r_i + r_j + skin; valid until some grain has moved skin/2 from where it
// was at the rebuild (then no pair outside the list can touch).
class NeighborList {
 public:
  NeighborList(const BroadphaseOptions& options, double skin);

  // Exact pairs, sorted by (i, j), from the broadphase's candidates.
  void rebuild(const Particles& grains, std::vector<CandidatePair>& out);

  double skin() const { return skin_; }
  // Positions at the last rebuild, by slot: the displacement criterion's origin.
  const std::vector<Vec3>& reference() const { return reference_; }
  std::size_t raw_candidates() const { return raw_.size(); }
  Broadphase& broadphase() { return *broadphase_; }

 private:
  std::unique_ptr<Broadphase> broadphase_;
  double skin_;
  std::vector<Vec3> reference_;
  std::vector<CandidatePair> raw_;
};

// Keeps the pairs of `raw` whose spheres are within `skin` of touching,
// sorted by (i, j), duplicates dropped. Shared by all strategies so that
// they agree to the pair.
void filter_and_sort_pairs(const Particles& grains, double skin, const std::vector<CandidatePair>& raw,
                           std::vector<CandidatePair>& out);

}  // namespace hf
