#pragma once
#include <memory>
#include <vector>

#include "broadphase/broadphase.hpp"

struct btBroadphaseProxy;

namespace hf {

class BulkLoadedAxisSweep;

// Bullet's sweep and prune, bt32BitAxisSweep3: per axis a sorted array of the
// boxes' quantized end points over fixed world bounds; a moved box's end
// points are sorted into place by swaps, and each swap of a min past a max
// point adds or removes a pair in the hashed pair cache. Cheap when grains
// move little between calls, which is when a neighbour list calls it.
//
// Two traps of the stock class are avoided:
// - inserting a proxy sorts its end points down from the top of each axis,
//   O(N) per proxy and O(N^2) for a sample (40 s for 50,000 grains, ~16 min for
//   200,000); sorted order along one axis fixes only one of the three axes, so
//   the first call (and any call that adds or removes more than 1/8 of the
//   grains) bulk-loads instead: end points sorted with std::sort, pairs found
//   by one sweep along x, exactly the pairs the stock insertion would give;
// - the ray-test accelerator (a hidden DBVT of every proxy, +70 % memory) is off.
// Boxes outside the world bounds are clamped to them by Bullet (more pairs,
// never fewer); find_pairs logs a warning when that happens.
class BulletSapBroadphase final : public Broadphase {
 public:
  BulletSapBroadphase(const Vec3& world_min, const Vec3& world_max);
  ~BulletSapBroadphase() override;
  std::string_view name() const override { return "sap"; }
  void find_pairs(const GrainBounds& grains, std::vector<CandidatePair>& out) override;
  std::size_t memory_bytes() const override;

 private:
  void rebuild(const GrainBounds& grains);

  Vec3 world_min_, world_max_;
  std::unique_ptr<BulkLoadedAxisSweep> sweep_;
  std::size_t capacity_ = 0;
  std::vector<btBroadphaseProxy*> proxy_of_id_;
  std::vector<std::uint32_t> slot_of_id_;
  bool warned_outside_ = false;
};

}  // namespace hf
