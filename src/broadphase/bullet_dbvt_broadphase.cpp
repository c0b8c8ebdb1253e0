#include "broadphase/bullet_dbvt_broadphase.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

#include <algorithm>
#include <limits>

#include "broadphase/bullet_convert.hpp"

namespace hf {

namespace {
// A leaf's data is its grain id (a pointer-sized integer, never dereferenced).
void* as_data(std::uint32_t id) { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(id)); }
std::uint32_t id_of(const btDbvtNode* leaf) {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(leaf->data));
}

struct PairWriter final : btDbvt::ICollide {
  const std::vector<std::uint32_t>* slot_of_id;
  std::vector<CandidatePair>* out;
  void Process(const btDbvtNode* a, const btDbvtNode* b) override {
    const std::uint32_t i = (*slot_of_id)[id_of(a)], j = (*slot_of_id)[id_of(b)];
    out->push_back(i < j ? CandidatePair{i, j} : CandidatePair{j, i});
  }
};
}  // namespace

BulletDbvtBroadphase::BulletDbvtBroadphase() : tree_(std::make_unique<btDbvt>()) {}

BulletDbvtBroadphase::~BulletDbvtBroadphase() = default;  // ~btDbvt frees every node

void BulletDbvtBroadphase::find_pairs(const GrainBounds& g, std::vector<CandidatePair>& out) {
  constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t max_id = 0;
  for (auto id : g.id) max_id = std::max(max_id, id);
  if (leaf_of_id_.size() <= max_id) leaf_of_id_.resize(max_id + 1, nullptr);
  slot_of_id_.assign(leaf_of_id_.size(), kAbsent);
  for (std::size_t k = 0; k < g.id.size(); ++k) slot_of_id_[g.id[k]] = static_cast<std::uint32_t>(k);

  for (std::size_t id = 0; id < leaf_of_id_.size(); ++id)
    if (leaf_of_id_[id] && slot_of_id_[id] == kAbsent) {
      tree_->remove(leaf_of_id_[id]);
      leaf_of_id_[id] = nullptr;
    }

  // Slot order is the Simulation's space-filling-curve order: neighbours are
  // inserted one after the other, which keeps the insertion walks in cache.
  for (std::size_t k = 0; k < g.id.size(); ++k) {
    const double h = g.radius[k] + g.pad;
    btDbvtVolume box = btDbvtVolume::FromMM(to_bt(g.position[k] - Vec3::Constant(h)),
                                            to_bt(g.position[k] + Vec3::Constant(h)));
    auto*& leaf = leaf_of_id_[g.id[k]];
    if (!leaf)
      leaf = tree_->insert(box, as_data(g.id[k]));
    else
      tree_->update(leaf, box);
  }

  out.clear();
  PairWriter writer;
  writer.slot_of_id = &slot_of_id_;
  writer.out = &out;
  tree_->collideTT(tree_->m_root, tree_->m_root, writer);
}

std::size_t BulletDbvtBroadphase::memory_bytes() const {
  const std::size_t nodes = tree_->m_leaves > 0 ? 2 * static_cast<std::size_t>(tree_->m_leaves) - 1 : 0;
  return nodes * sizeof(btDbvtNode) + tree_->m_stkStack.capacity() * sizeof(btDbvt::sStkNN) +
         leaf_of_id_.capacity() * sizeof(void*) + slot_of_id_.capacity() * sizeof(std::uint32_t);
}

}  // namespace hf
