#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec3.hpp"

namespace hf {

// Slots i < j whose padded bounding boxes overlap.
struct CandidatePair {
  std::uint32_t i, j;
  friend bool operator==(const CandidatePair&, const CandidatePair&) = default;
};

// What a broadphase sees of the grains at a pair-list rebuild: each grain's box
// is [x - (r + pad), x + (r + pad)] per axis. Slots change between calls
// (removal, re-ordering); ids do not, so strategies that keep state between
// calls (Bullet's proxies) key it by id.
struct GrainBounds {
  std::span<const Vec3> position;
  std::span<const double> radius;
  std::span<const std::uint32_t> id;
  double pad;
};

// Stage 1 of contact detection: candidate pairs from bounding boxes.
// A strategy may return a superset of the overlapping boxes (Bullet pads its
// own), in any order, each unordered pair once with i < j; the neighbour list
// filters them exactly in double precision and sorts them, so that every
// strategy yields the same pair set.
class Broadphase {
 public:
  virtual ~Broadphase() = default;
  virtual std::string_view name() const = 0;
  virtual void find_pairs(const GrainBounds& grains, std::vector<CandidatePair>& out) = 0;
  virtual std::size_t memory_bytes() const = 0;  // the strategy's own structures
};

struct BroadphaseOptions {
  std::string strategy = "dbvt";  // dbvt | sap | brute | grid
  Vec3 world_min = Vec3::Constant(-100.0);  // sweep-and-prune needs world bounds
  Vec3 world_max = Vec3::Constant(100.0);
};

// Throws std::invalid_argument naming the strategy when it is unknown.
std::unique_ptr<Broadphase> make_broadphase(const BroadphaseOptions& options);

// Names accepted by make_broadphase, in the order benches list them.
std::span<const std::string_view> broadphase_strategies();

}  // namespace hf
