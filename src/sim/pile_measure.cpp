#include "sim/pile_measure.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace hf {

PileMeasure measure_pile(const Particles& g, const Hopper& hopper) {
  PileMeasure m;
  const double H = hopper.top(), z_lo = 0.1 * H, z_hi = 0.8 * H;
  // The band's volume by the midpoint rule on radius_at (exact enough for a cone, and a mesh).
  constexpr int kLevels = 400;
  double band = 0;
  for (int k = 0; k < kLevels; ++k) {
    const double r = hopper.radius_at(z_lo + (k + 0.5) * (z_hi - z_lo) / kLevels);
    band += std::numbers::pi * r * r * (z_hi - z_lo) / kLevels;
  }
  double solid = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double z = g.position[k].z(), r = g.radius[k];
    if (z >= z_lo && z <= z_hi) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  m.solid_fraction = band > 0 ? solid / band : 0;

  constexpr double kColumn = 2;
  const double reach = 0.8 * hopper.inlet_radius();
  std::map<std::pair<long, long>, double> top;  // ordered: the result does not depend on hashing
  for (std::size_t k = 0; k < g.size(); ++k) {
    const long i = static_cast<long>(std::floor(g.position[k].x() / kColumn));
    const long j = static_cast<long>(std::floor(g.position[k].y() / kColumn));
    if (std::hypot((i + 0.5) * kColumn, (j + 0.5) * kColumn) > reach) continue;
    auto [it, fresh] = top.try_emplace({i, j}, g.position[k].z() + g.radius[k]);
    if (!fresh) it->second = std::max(it->second, g.position[k].z() + g.radius[k]);
  }
  std::vector<double> tops;
  for (const auto& [cell, z] : top) tops.push_back(z);
  m.columns = tops.size();
  if (!tops.empty()) {
    std::sort(tops.begin(), tops.end());
    const std::size_t h = tops.size() / 2;
    m.surface = tops.size() % 2 ? tops[h] : 0.5 * (tops[h - 1] + tops[h]);
  }
  return m;
}

}  // namespace hf
