#include "contact/pair_contacts.hpp"

#include <stdexcept>

namespace hf {

void PairContacts::reset(std::vector<CandidatePair> sorted_pairs, std::size_t n_grains) {
  pair = std::move(sorted_pairs);
  const std::size_t p = pair.size();
  shear.assign(p, Vec3::Zero());
  spring_live.assign(p, 0);
  dashpot.assign(p, 0.0);

  const std::size_t nb = (n_grains + kBlockGrains - 1) / kBlockGrains;
  block_first_pair.assign(nb + 1, 0);
  crossing_j_offset.assign(n_grains + 1, 0);
  for (const auto& c : pair) {
    if (!(c.i < c.j && c.j < n_grains)) throw std::logic_error("pair list: a pair without i < j < n");
    ++block_first_pair[c.i / kBlockGrains + 1];
    if (c.j / kBlockGrains != c.i / kBlockGrains) ++crossing_j_offset[c.j + 1];
  }
  for (std::size_t b = 0; b < nb; ++b) block_first_pair[b + 1] += block_first_pair[b];
  for (std::size_t g = 0; g < n_grains; ++g) crossing_j_offset[g + 1] += crossing_j_offset[g];
  crossing_sums.assign(crossing_j_offset[n_grains], ForceSums{});  // stamp 0: never current

  std::vector<std::uint32_t> next(crossing_j_offset.begin(), crossing_j_offset.end() - 1);
  crossing_slot.assign(p, kNotCrossing);
  touching_list.resize(p);
  for (std::size_t q = 0; q < p; ++q)
    if (pair[q].j / kBlockGrains != pair[q].i / kBlockGrains) crossing_slot[q] = next[pair[q].j]++;
}

void WallContacts::reset_sizes(std::size_t blocks) {
  const std::size_t n = candidates.grain.size() * kMaxWallTouches;
  touches.assign(n, WallTouch{Vec3::Zero(), 0.0});
  count.assign(candidates.grain.size(), 0);
  shear.assign(n, Vec3::Zero());
  // Candidates are ascending slots: each block's are one run.
  block_first.assign(blocks + 1, 0);
  std::size_t k = 0;
  for (std::size_t b = 0; b <= blocks; ++b) {
    const std::size_t g_begin = b * PairContacts::kBlockGrains;
    while (k < candidates.grain.size() && candidates.grain[k] < g_begin) ++k;
    block_first[b] = static_cast<std::uint32_t>(k);
  }
  block_first[blocks] = static_cast<std::uint32_t>(candidates.grain.size());
}

}  // namespace hf
