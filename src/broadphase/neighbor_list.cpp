#include "broadphase/neighbor_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace hf {

NeighborList::NeighborList(const BroadphaseOptions& options, double skin)
    : broadphase_(make_broadphase(options)), skin_(skin) {
  if (!(skin > 0)) throw std::invalid_argument("broadphase.skin must be > 0");
}

void NeighborList::rebuild(const Particles& grains, std::vector<CandidatePair>& out) {
  broadphase_->find_pairs({grains.position, grains.radius, grains.id, 0.5 * skin_}, raw_);
  filter_and_sort_pairs(grains, skin_, raw_, out);
  reference_ = grains.position;
}

void filter_and_sort_pairs(const Particles& g, double skin, const std::vector<CandidatePair>& raw,
                           std::vector<CandidatePair>& out) {
  out.clear();
  out.reserve(raw.size());
  for (const auto& c : raw) {
    const double reach = g.radius[c.i] + g.radius[c.j] + skin;
    if ((g.position[c.i] - g.position[c.j]).squaredNorm() < reach * reach) out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const CandidatePair& a, const CandidatePair& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace hf
