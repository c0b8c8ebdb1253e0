#include "broadphase/bullet_sap_broadphase.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "broadphase/bullet_convert.hpp"
#include "core/log.hpp"

namespace hf {

namespace {
void* user_pointer(std::uint32_t id) { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(id) + 1); }
std::uint32_t id_of(const btBroadphaseProxy* p) {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(p->m_clientObject) - 1);
}
}  // namespace

// bt32BitAxisSweep3 with a bulk insertion into an empty sweep. It writes the
// protected arrays directly, in the layout addHandle() keeps: edge 0 and edge
// 2n+1 of each axis are the sentinels (handle 0), edges in between sorted by
// quantized position (min points even, max points odd, so a min never ties a
// max), each handle's m_minEdges/m_maxEdges the indices of its two edges.
class BulkLoadedAxisSweep final : public bt32BitAxisSweep3 {
 public:
  BulkLoadedAxisSweep(const btVector3& lo, const btVector3& hi, unsigned capacity)
      : bt32BitAxisSweep3(lo, hi, capacity, nullptr, /*disableRaycastAccelerator=*/true) {}

  void bulk_add(const std::vector<btVector3>& lo, const std::vector<btVector3>& hi,
                const std::vector<std::uint32_t>& ids, std::vector<btBroadphaseProxy*>& proxy_of_id) {
    if (m_numHandles != 0) throw std::logic_error("bulk_add needs an empty sweep");
    const std::size_t n = lo.size();
    std::vector<unsigned> handle(n);
    std::array<std::vector<Edge>, 3> edges;
    for (auto& e : edges) e.resize(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
      const unsigned h = allocHandle();
      handle[k] = h;
      Handle* H = getHandle(h);
      H->m_uniqueId = static_cast<int>(h);
      H->m_clientObject = user_pointer(ids[k]);
      H->m_collisionFilterGroup = 1;
      H->m_collisionFilterMask = -1;
      H->m_aabbMin = lo[k];
      H->m_aabbMax = hi[k];
      H->m_dbvtProxy = nullptr;
      unsigned qmin[3], qmax[3];
      quantize(qmin, lo[k], 0);
      quantize(qmax, hi[k], 1);
      for (int a = 0; a < 3; ++a) {
        edges[a][2 * k] = Edge{qmin[a], h};
        edges[a][2 * k + 1] = Edge{qmax[a], h};
      }
      proxy_of_id[ids[k]] = H;
    }
    const unsigned last = static_cast<unsigned>(2 * n + 1);
    for (int a = 0; a < 3; ++a) {
      std::sort(edges[a].begin(), edges[a].end(), [](const Edge& x, const Edge& y) { return x.m_pos < y.m_pos; });
      Edge* E = m_pEdges[a];
      E[0].m_pos = 0;
      E[0].m_handle = 0;
      for (std::size_t i = 0; i < 2 * n; ++i) {
        E[i + 1] = edges[a][i];
        Handle* H = getHandle(E[i + 1].m_handle);
        (E[i + 1].IsMax() ? H->m_maxEdges[a] : H->m_minEdges[a]) = static_cast<unsigned>(i + 1);
      }
      E[last].m_pos = m_handleSentinel;
      E[last].m_handle = 0;
      m_pHandles[0].m_minEdges[a] = 0;
      m_pHandles[0].m_maxEdges[a] = last;
    }

    // Sweep along x: at a box's min point every open box is a pair candidate;
    // it is a pair when the edge intervals overlap on y and z too, the test
    // (testOverlap2D) the incremental sorting applies.
    struct Open {
      unsigned min1, max1, min2, max2;
      Handle* h;
    };
    std::vector<Open> open;
    std::vector<std::size_t> where(m_maxHandles, 0);
    for (unsigned i = 1; i < last; ++i) {
      const Edge& e = m_pEdges[0][i];
      Handle* H = getHandle(e.m_handle);
      if (e.IsMax()) {
        const std::size_t w = where[e.m_handle];
        open[w] = open.back();
        where[open[w].h->m_uniqueId] = w;
        open.pop_back();
        continue;
      }
      const Open me{H->m_minEdges[1], H->m_maxEdges[1], H->m_minEdges[2], H->m_maxEdges[2], H};
      for (const Open& o : open)
        if (!(me.max1 < o.min1 || o.max1 < me.min1 || me.max2 < o.min2 || o.max2 < me.min2))
          m_pairCache->addOverlappingPair(H, o.h);
      where[e.m_handle] = open.size();
      open.push_back(me);
    }
  }

  std::size_t capacity_bytes() const {
    return static_cast<std::size_t>(m_maxHandles) * (sizeof(Handle) + 3 * 2 * sizeof(Edge));
  }
};

BulletSapBroadphase::BulletSapBroadphase(const Vec3& world_min, const Vec3& world_max)
    : world_min_(world_min), world_max_(world_max) {
  if (!(world_max.array() > world_min.array()).all()) {
    std::ostringstream os;
    os << "sweep-and-prune world bounds: max (" << world_max.transpose() << ") must exceed min ("
       << world_min.transpose() << ") on every axis";
    throw std::invalid_argument(os.str());
  }
}

BulletSapBroadphase::~BulletSapBroadphase() = default;

void BulletSapBroadphase::rebuild(const GrainBounds& g) {
  const std::size_t n = g.id.size();
  capacity_ = std::max<std::size_t>(1024, n + n / 4);
  sweep_.reset();  // frees the old handles and pair cache first
  sweep_ = std::make_unique<BulkLoadedAxisSweep>(to_bt(world_min_), to_bt(world_max_), static_cast<unsigned>(capacity_));
  std::fill(proxy_of_id_.begin(), proxy_of_id_.end(), nullptr);
  std::vector<btVector3> lo(n), hi(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double h = g.radius[k] + g.pad;
    lo[k] = to_bt(g.position[k] - Vec3::Constant(h));
    hi[k] = to_bt(g.position[k] + Vec3::Constant(h));
  }
  sweep_->bulk_add(lo, hi, std::vector<std::uint32_t>(g.id.begin(), g.id.end()), proxy_of_id_);
}

void BulletSapBroadphase::find_pairs(const GrainBounds& g, std::vector<CandidatePair>& out) {
  constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();
  const std::size_t n = g.id.size();
  std::uint32_t max_id = 0;
  for (auto id : g.id) max_id = std::max(max_id, id);
  if (proxy_of_id_.size() <= max_id) proxy_of_id_.resize(max_id + 1, nullptr);
  slot_of_id_.assign(proxy_of_id_.size(), kAbsent);
  for (std::size_t k = 0; k < n; ++k) slot_of_id_[g.id[k]] = static_cast<std::uint32_t>(k);

  if (!warned_outside_)
    for (std::size_t k = 0; k < n; ++k) {
      const double h = g.radius[k] + g.pad;
      if ((g.position[k].array() - h < world_min_.array()).any() ||
          (g.position[k].array() + h > world_max_.array()).any()) {
        log_warning("sap broadphase: a grain's box leaves the world bounds; Bullet clamps it (more pairs, slower)");
        warned_outside_ = true;
        break;
      }
    }

  std::size_t removed = 0, added = 0;
  for (std::size_t id = 0; id < proxy_of_id_.size(); ++id)
    removed += proxy_of_id_[id] && slot_of_id_[id] == kAbsent;
  for (std::size_t k = 0; k < n; ++k) added += proxy_of_id_[g.id[k]] == nullptr;

  // Each removal or insertion sorts its end points across an axis (O(N)), and a
  // removal also scans the pair cache: beyond a few, loading afresh is cheaper.
  if (!sweep_ || n > capacity_ || 8 * (removed + added) > n) {
    rebuild(g);
  } else {
    for (std::size_t id = 0; id < proxy_of_id_.size(); ++id)
      if (proxy_of_id_[id] && slot_of_id_[id] == kAbsent) {
        sweep_->destroyProxy(proxy_of_id_[id], nullptr);
        proxy_of_id_[id] = nullptr;
      }
    for (std::size_t k = 0; k < n; ++k) {
      const double h = g.radius[k] + g.pad;
      const btVector3 lo = to_bt(g.position[k] - Vec3::Constant(h));
      const btVector3 hi = to_bt(g.position[k] + Vec3::Constant(h));
      auto*& proxy = proxy_of_id_[g.id[k]];
      if (!proxy)
        proxy = sweep_->createProxy(lo, hi, SPHERE_SHAPE_PROXYTYPE, user_pointer(g.id[k]), 1, -1, nullptr);
      else
        sweep_->setAabb(proxy, lo, hi, nullptr);
    }
  }
  sweep_->calculateOverlappingPairs(nullptr);  // a no-op with the immediate-removal cache; kept for the contract

  const btOverlappingPairCache* cache = sweep_->getOverlappingPairCache();
  const int np = cache->getNumOverlappingPairs();
  const btBroadphasePair* pairs = cache->getOverlappingPairArrayPtr();
  out.clear();
  out.reserve(np);
  for (int p = 0; p < np; ++p) {
    const auto a = slot_of_id_[id_of(pairs[p].m_pProxy0)];
    const auto b = slot_of_id_[id_of(pairs[p].m_pProxy1)];
    out.push_back(a < b ? CandidatePair{a, b} : CandidatePair{b, a});
  }
}

std::size_t BulletSapBroadphase::memory_bytes() const {
  if (!sweep_) return 0;
  return sweep_->capacity_bytes() +
         sweep_->getOverlappingPairCache()->getNumOverlappingPairs() * (sizeof(btBroadphasePair) + 2 * sizeof(int)) +
         proxy_of_id_.capacity() * sizeof(void*) + slot_of_id_.capacity() * sizeof(std::uint32_t);
}

}  // namespace hf
