#include "broadphase/bullet_dbvt_broadphase.hpp"

#include <btBulletCollisionCommon.h>

#include <limits>

#include "broadphase/bullet_convert.hpp"

namespace hf {

BulletDbvtBroadphase::BulletDbvtBroadphase() : tree_(std::make_unique<btDbvtBroadphase>()) {
  // gDbvtMargin is a process-wide global that fattens every leaf; ours is the skin.
  gDbvtMargin = 0;
  tree_->setVelocityPrediction(0);
  // Stale pairs are otherwise dropped only a few percent per call.
  tree_->m_cupdates = 100;
}

BulletDbvtBroadphase::~BulletDbvtBroadphase() {
  for (auto* p : proxy_of_id_)
    if (p) tree_->destroyProxy(p, nullptr);
}

void BulletDbvtBroadphase::find_pairs(const GrainBounds& g, std::vector<CandidatePair>& out) {
  constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t max_id = 0;
  for (auto id : g.id) max_id = std::max(max_id, id);
  if (proxy_of_id_.size() <= max_id) proxy_of_id_.resize(max_id + 1, nullptr);
  slot_of_id_.assign(proxy_of_id_.size(), kAbsent);
  for (std::size_t k = 0; k < g.id.size(); ++k) slot_of_id_[g.id[k]] = static_cast<std::uint32_t>(k);

  for (std::size_t id = 0; id < proxy_of_id_.size(); ++id)
    if (proxy_of_id_[id] && slot_of_id_[id] == kAbsent) {
      tree_->destroyProxy(proxy_of_id_[id], nullptr);
      proxy_of_id_[id] = nullptr;
    }

  for (std::size_t k = 0; k < g.id.size(); ++k) {
    const double h = g.radius[k] + g.pad;
    const btVector3 lo = to_bt(g.position[k] - Vec3::Constant(h));
    const btVector3 hi = to_bt(g.position[k] + Vec3::Constant(h));
    auto*& proxy = proxy_of_id_[g.id[k]];
    // The user pointer is id + 1: Bullet's brute-force broadphase treats 0 as a free slot.
    if (!proxy)
      proxy = tree_->createProxy(lo, hi, SPHERE_SHAPE_PROXYTYPE,
                                 reinterpret_cast<void*>(static_cast<std::uintptr_t>(g.id[k]) + 1), 1, -1, nullptr);
    else
      tree_->setAabbForceUpdate(proxy, lo, hi, nullptr);
  }
  tree_->calculateOverlappingPairs(nullptr);

  const btOverlappingPairCache* cache = tree_->getOverlappingPairCache();
  const int n = cache->getNumOverlappingPairs();
  const btBroadphasePair* pairs = cache->getOverlappingPairArrayPtr();
  out.clear();
  out.reserve(n);
  for (int p = 0; p < n; ++p) {
    const auto a = slot_of_id_[reinterpret_cast<std::uintptr_t>(pairs[p].m_pProxy0->m_clientObject) - 1];
    const auto b = slot_of_id_[reinterpret_cast<std::uintptr_t>(pairs[p].m_pProxy1->m_clientObject) - 1];
    out.push_back(a < b ? CandidatePair{a, b} : CandidatePair{b, a});
  }
}

std::size_t BulletDbvtBroadphase::memory_bytes() const {
  const auto& sets = tree_->m_sets;
  const std::size_t nodes = 2 * static_cast<std::size_t>(sets[0].m_leaves + sets[1].m_leaves);
  return nodes * sizeof(btDbvtNode) + proxy_of_id_.size() * (sizeof(btDbvtProxy) + sizeof(void*)) +
         tree_->getOverlappingPairCache()->getNumOverlappingPairs() * (sizeof(btBroadphasePair) + sizeof(int)) +
         slot_of_id_.capacity() * sizeof(std::uint32_t);
}

}  // namespace hf
