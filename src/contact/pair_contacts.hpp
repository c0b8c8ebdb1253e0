#pragma once
#include <cstdint>
#include <vector>

#include "broadphase/broadphase.hpp"
#include "contact/force_sums.hpp"
#include "core/vec3.hpp"
#include "walls/wall.hpp"

namespace hf {

// The flat pair array walked every step between rebuilds, sorted by (i, j), i < j.
//
// The pair loop runs over fixed blocks of kBlockGrains consecutive slots, each
// block by one thread: a pair's force goes straight into grain i (its block's)
// and, when j is in the same block, into j; only pairs whose j lies in a later
// block ("crossing" pairs) store their force, which j gathers afterwards. With
// slots in space-filling-curve order most pairs stay inside a block, so little
// crosses memory twice. The blocks do not depend on the thread count, and each
// is summed in pair order, so the forces are bitwise identical for any number
// of threads.
struct PairContacts {
  static constexpr std::uint32_t kBlockGrains = 2048;

  std::vector<CandidatePair> pair;
  std::vector<Vec3> shear;          // tangential spring elongation, 0 when apart
  // 1 where the spring may be nonzero: the pair touched at the last force
  // evaluation, or a spring was carried over to it. Set with the springs.
  std::vector<std::uint8_t> spring_live;
  std::vector<double> dashpot;      // c_n = 2 gamma sqrt(m_eff k_n), fixed per pair between rebuilds

  // Pairs of block b (its grains as i) are [block_first_pair[b], block_first_pair[b+1]).
  std::vector<std::uint32_t> block_first_pair;
  // Per pair: its crossing slot, or kNotCrossing when j is in i's block.
  static constexpr std::uint32_t kNotCrossing = 0xffffffffu;
  std::vector<std::uint32_t> crossing_slot;
  // Scratch of the pair loop: block b lists its touching pairs in [block_first_pair[b], ...).
  std::vector<std::uint32_t> touching_list;

  // The crossing slots, numbered in order of j and, for one j, in pair order:
  // grain g's are [crossing_j_offset[g], crossing_j_offset[g+1]), so that its
  // gather reads them in one run (the blocks' stores are the scattered side).
  // A slot is valid only when it carries the current force evaluation's stamp
  // (see ForceSums): pairs apart leave their slots as they were.
  std::vector<ForceSums> crossing_sums;
  std::vector<std::uint32_t> crossing_j_offset;

  std::size_t size() const { return pair.size(); }
  std::size_t blocks() const { return block_first_pair.size() - 1; }
  // Sizes the per-pair arrays (shear zeroed) and builds the blocks for n grains.
  // Throws std::logic_error unless every pair has i < j (the loop's race freedom rests on it).
  void reset(std::vector<CandidatePair> sorted_pairs, std::size_t n_grains);
};

// One wall's candidates with their touches and springs, indexed
// k * kMaxWallTouches + t for candidate k's touch t.
struct WallContacts {
  WallCandidates candidates;
  std::vector<WallTouch> touches;
  std::vector<std::uint8_t> count;
  std::vector<Vec3> shear;
  // Candidates of the pair loop's block b: [block_first[b], block_first[b+1]).
  std::vector<std::uint32_t> block_first;
  void reset_sizes(std::size_t blocks);  // after candidates changed: shear zeroed
};

}  // namespace hf
