#pragma once
#include <memory>
#include <vector>

#include "broadphase/broadphase.hpp"

class btDbvtBroadphase;
struct btBroadphaseProxy;

namespace hf {

// Bullet's dynamic AABB tree (btDbvtBroadphase) with its hashed pair cache.
// Proxies persist between rebuilds, keyed by grain id, and are re-fitted to
// the new boxes; the tree's own fattening (gDbvtMargin, velocity prediction)
// is switched off because the neighbour list's skin already is the margin.
class BulletDbvtBroadphase final : public Broadphase {
 public:
  BulletDbvtBroadphase();
  ~BulletDbvtBroadphase() override;
  std::string_view name() const override { return "dbvt"; }
  void find_pairs(const GrainBounds& grains, std::vector<CandidatePair>& out) override;
  std::size_t memory_bytes() const override;

 private:
  std::unique_ptr<btDbvtBroadphase> tree_;
  std::vector<btBroadphaseProxy*> proxy_of_id_;
  std::vector<std::uint32_t> slot_of_id_;
};

}  // namespace hf
