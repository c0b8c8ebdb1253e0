#include "broadphase/bullet_brute_force_broadphase.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <limits>

#include "broadphase/bullet_convert.hpp"

namespace hf {

BulletBruteForceBroadphase::BulletBruteForceBroadphase() { reset(1024); }

BulletBruteForceBroadphase::~BulletBruteForceBroadphase() {
  for (auto* p : proxy_of_id_)
    if (p) broadphase_->destroyProxy(p, nullptr);
}

void BulletBruteForceBroadphase::reset(std::size_t capacity) {
  for (auto*& p : proxy_of_id_)
    if (p) {
      broadphase_->destroyProxy(p, nullptr);
      p = nullptr;
    }
  broadphase_ = std::make_unique<btSimpleBroadphase>(static_cast<int>(capacity));
  capacity_ = capacity;
  live_ = 0;
}

void BulletBruteForceBroadphase::find_pairs(const GrainBounds& g, std::vector<CandidatePair>& out) {
  constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();
  // createProxy on a full pool asserts (release: returns null), so grow first.
  if (g.id.size() > capacity_) reset(std::max(2 * capacity_, g.id.size()));

  std::uint32_t max_id = 0;
  for (auto id : g.id) max_id = std::max(max_id, id);
  if (proxy_of_id_.size() <= max_id) proxy_of_id_.resize(max_id + 1, nullptr);
  slot_of_id_.assign(proxy_of_id_.size(), kAbsent);
  for (std::size_t k = 0; k < g.id.size(); ++k) slot_of_id_[g.id[k]] = static_cast<std::uint32_t>(k);

  for (std::size_t id = 0; id < proxy_of_id_.size(); ++id)
    if (proxy_of_id_[id] && slot_of_id_[id] == kAbsent) {
      broadphase_->destroyProxy(proxy_of_id_[id], nullptr);
      proxy_of_id_[id] = nullptr;
      --live_;
    }

  for (std::size_t k = 0; k < g.id.size(); ++k) {
    const double h = g.radius[k] + g.pad;
    const btVector3 lo = to_bt(g.position[k] - Vec3::Constant(h));
    const btVector3 hi = to_bt(g.position[k] + Vec3::Constant(h));
    auto*& proxy = proxy_of_id_[g.id[k]];
    // btSimpleBroadphase marks a free handle by a null user pointer and skips
    // it silently: the user pointer is id + 1, never 0.
    if (!proxy) {
      proxy = broadphase_->createProxy(lo, hi, SPHERE_SHAPE_PROXYTYPE,
                                       reinterpret_cast<void*>(static_cast<std::uintptr_t>(g.id[k]) + 1), 1, -1,
                                       nullptr);
      ++live_;
    } else {
      broadphase_->setAabb(proxy, lo, hi, nullptr);
    }
  }
  broadphase_->calculateOverlappingPairs(nullptr);

  // The hashed pair cache keeps a pair until the boxes part, which
  // calculateOverlappingPairs checks for every box pair: its content is exactly
  // the overlapping boxes.
  const btOverlappingPairCache* cache = broadphase_->getOverlappingPairCache();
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

std::size_t BulletBruteForceBroadphase::memory_bytes() const {
  return capacity_ * sizeof(btSimpleBroadphaseProxy) +
         broadphase_->getOverlappingPairCache()->getNumOverlappingPairs() * (sizeof(btBroadphasePair) + 2 * sizeof(int)) +
         (proxy_of_id_.capacity() + 0) * sizeof(void*) + slot_of_id_.capacity() * sizeof(std::uint32_t);
}

}  // namespace hf
