#include "sim/packing_overlap_check.hpp"

#include <algorithm>
#include <string>

#include "broadphase/neighbor_list.hpp"
#include "core/vec3_text.hpp"

namespace hf {

void check_grains_apart(const Config& c, const Particles& g, const std::vector<std::size_t>& record) {
  const double limit = c.real("watchdog.max_overlap_fraction");
  BroadphaseOptions grid;
  grid.strategy = "grid";  // no world box needed, linear in the grains
  NeighborList list(grid, 1e-9);
  std::vector<CandidatePair> pairs;
  list.rebuild(g, pairs);
  const std::string src = c.str("sample.source");
  const bool csv = !(src.size() >= 3 && src.compare(src.size() - 3, 3, ".h5") == 0);
  const char* what = csv ? "line" : "row";
  std::size_t beyond = 0;
  double worst = 0;
  CandidatePair worst_pair{0, 0};
  for (const auto& [i, j] : pairs) {
    const double distance = (g.position[i] - g.position[j]).norm();
    // Whatever the bound: the law finds no normal between them and leaves them inside each other.
    if (distance == 0)
      throw ConfigError("config: sample.source = '" + src + "': the grains of " + what + "s " +
                        std::to_string(std::min(record.at(i), record.at(j))) + " and " +
                        std::to_string(std::max(record.at(i), record.at(j))) + " have one centre " +
                        fmt(g.position[i]) + "; accepted: grains with distinct centres");
    const double fraction = (g.radius[i] + g.radius[j] - distance) / std::min(g.radius[i], g.radius[j]);
    if (!(fraction > limit)) continue;
    ++beyond;
    if (fraction > worst) worst = fraction, worst_pair = {i, j};
  }
  if (beyond == 0) return;
  const auto [i, j] = worst_pair;
  const std::size_t a = std::min(record.at(i), record.at(j)), b = std::max(record.at(i), record.at(j));
  const std::size_t first = record.at(i) == a ? i : j, second = first == i ? j : i;
  throw ConfigError("config: sample.source = '" + src + "': the grains of " + what + "s " + std::to_string(a) +
                    " and " + std::to_string(b) + " (centres " + fmt(g.position[first]) + " and " +
                    fmt(g.position[second]) + ", diameters " + fmt(2 * g.radius[first]) + " and " +
                    fmt(2 * g.radius[second]) + ") overlap by " + fmt(worst) + " of the smaller radius, the most of " +
                    std::to_string(beyond) + (beyond == 1 ? " pair" : " pairs") +
                    " beyond the bound; accepted: overlaps up to watchdog.max_overlap_fraction = " +
                    c.str("watchdog.max_overlap_fraction") + " of the smaller radius");
}

}  // namespace hf
