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
  block_first_crossing.assign(nb + 1, 0);
  std::vector<std::uint32_t> crossing_per_j(n_grains, 0);
  for (const auto& c : pair) {
    if (!(c.i < c.j && c.j < n_grains)) throw std::logic_error("pair list: a pair without i < j < n");
    const std::uint32_t b = c.i / kBlockGrains;
    ++block_first_pair[b + 1];
    if (c.j / kBlockGrains != b) {
      ++block_first_crossing[b + 1];
      ++crossing_per_j[c.j];
    }
  }
  for (std::size_t b = 0; b < nb; ++b) {
    block_first_pair[b + 1] += block_first_pair[b];
    block_first_crossing[b + 1] += block_first_crossing[b];
  }
  const std::uint32_t nc = block_first_crossing[nb];
  crossing_sums.assign(nc, ForceSums{});
  crossing_touching.assign(nc, 0);

  crossing_j_offset.assign(n_grains + 1, 0);
  for (std::size_t g = 0; g < n_grains; ++g) crossing_j_offset[g + 1] = crossing_j_offset[g] + crossing_per_j[g];
  crossing_entry.resize(nc);
  std::vector<std::uint32_t> fill(crossing_j_offset.begin(), crossing_j_offset.end() - 1);
  crossing_slot.assign(p, kNotCrossing);
  touching_list.resize(p);
  std::uint32_t e = 0;
  for (std::size_t q = 0; q < p; ++q)
    if (pair[q].j / kBlockGrains != pair[q].i / kBlockGrains) {
      crossing_slot[q] = e;
      crossing_entry[fill[pair[q].j]++] = e++;
    }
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
