#pragma once
#include <memory>
#include <vector>

#include "broadphase/broadphase.hpp"

struct btDbvt;
struct btDbvtNode;

namespace hf {

// Bullet's dynamic AABB tree (btDbvt, the tree inside btDbvtBroadphase), used
// bare: one leaf per grain, kept between calls and keyed by grain id; a call
// re-fits every leaf to its new box (btDbvt::update: remove and re-insert,
// O(log N)), inserts new grains, removes gone ones, then one self-collision of
// the tree (btDbvt::collideTT(root, root)) writes the overlapping leaf pairs
// straight into the output.
//
// Why not btDbvtBroadphase itself (measured, 50,000 grains, this machine):
// its per-proxy query on insertion and re-fit plus the hashed pair cache cost
// 0.72 s to build and 0.76 s to update; with m_deferedcollide (one tree-vs-tree
// pass) 0.31 s and 0.15 s; the bare tree 0.12 s and 0.09 s, the same as the
// cell list. optimizeTopDown() was tried too: +0.35 s per build for no faster
// collide. The bare tree also has no fattening to switch off: the leaves are
// exactly the boxes given (btDbvtBroadphase pads by the global gDbvtMargin and
// a velocity prediction, 22 % more pairs; that global is left alone here).
class BulletDbvtBroadphase final : public Broadphase {
 public:
  BulletDbvtBroadphase();
  ~BulletDbvtBroadphase() override;
  std::string_view name() const override { return "dbvt"; }
  void find_pairs(const GrainBounds& grains, std::vector<CandidatePair>& out) override;
  std::size_t memory_bytes() const override;

 private:
  std::unique_ptr<btDbvt> tree_;
  std::vector<btDbvtNode*> leaf_of_id_;
  std::vector<std::uint32_t> slot_of_id_;
};

}  // namespace hf
