#include "contact/pair_contacts.hpp"

namespace hf {

void PairContacts::reset(std::vector<CandidatePair> sorted_pairs, std::size_t n_grains) {
  pair = std::move(sorted_pairs);
  const std::size_t p = pair.size();
  shear.assign(p, Vec3::Zero());
  dashpot.assign(p, 0.0);
  force.assign(p, Vec3::Zero());
  torque_per_arm.assign(p, Vec3::Zero());
  touching.assign(p, 0);

  first_as_i.assign(n_grains + 1, 0);
  as_j_offset.assign(n_grains + 1, 0);
  for (const auto& c : pair) {
    ++first_as_i[c.i + 1];
    ++as_j_offset[c.j + 1];
  }
  for (std::size_t g = 0; g < n_grains; ++g) {
    first_as_i[g + 1] += first_as_i[g];
    as_j_offset[g + 1] += as_j_offset[g];
  }
  as_j_pair.resize(p);
  std::vector<std::uint32_t> fill(as_j_offset.begin(), as_j_offset.end() - 1);
  for (std::size_t k = 0; k < p; ++k) as_j_pair[fill[pair[k].j]++] = static_cast<std::uint32_t>(k);
}

void WallContacts::reset_sizes() {
  const std::size_t n = candidates.grain.size() * kMaxWallTouches;
  touches.assign(n, WallTouch{Vec3::Zero(), 0.0});
  count.assign(candidates.grain.size(), 0);
  shear.assign(n, Vec3::Zero());
}

}  // namespace hf
