#include "sampling_grid.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace hf::analysis {

int HalfPlaneGrid::index_of(int i_r, int i_z) const {
  // Points are generated row by row (i_z outer), so a linear scan of a row is short; maps are small.
  for (std::size_t k = 0; k < r.size(); ++k)
    if (ir[k] == i_r && iz[k] == i_z) return static_cast<int>(k);
  return -1;
}

namespace {
HalfPlaneGrid grid_with_spacing(const HopperGeometry& hopper, int n_planes, double h) {
  HalfPlaneGrid g;
  g.spacing = h;
  for (int k = 0; k < n_planes; ++k) g.theta.push_back(2 * std::numbers::pi * k / n_planes);
  for (int i_z = 0;; ++i_z) {
    const double z = (i_z + 0.5) * h;
    if (z >= hopper.height) break;
    g.n_z = i_z + 1;
    for (int i_r = 0;; ++i_r) {
      const double r = i_r * h;
      if (!hopper.inside(r, z)) break;
      g.r.push_back(r);
      g.z.push_back(z);
      g.ir.push_back(i_r);
      g.iz.push_back(i_z);
      g.n_r = std::max(g.n_r, i_r + 1);
    }
  }
  return g;
}
}  // namespace

HalfPlaneGrid make_half_plane_grid(const HopperGeometry& hopper, int n_planes, double spacing, int target_points) {
  if (n_planes < 1) throw std::invalid_argument("grid: number of half-planes must be >= 1");
  if (spacing > 0) return grid_with_spacing(hopper, n_planes, spacing);
  if (target_points < 4) throw std::invalid_argument("grid: target points per half-plane must be >= 4");
  // The count is a step function of the spacing: refine a few times from the area estimate.
  double h = std::sqrt(hopper.half_plane_area() / target_points);
  HalfPlaneGrid best = grid_with_spacing(hopper, n_planes, h);
  for (int it = 0; it < 8; ++it) {
    const double ratio = static_cast<double>(best.size()) / target_points;
    if (std::abs(ratio - 1) < 0.02) break;
    h *= std::sqrt(ratio);
    HalfPlaneGrid g = grid_with_spacing(hopper, n_planes, h);
    if (std::abs(static_cast<double>(g.size()) - target_points) < std::abs(static_cast<double>(best.size()) - target_points))
      best = std::move(g);
  }
  return best;
}

std::vector<double> make_axis_grid(double z_top, double spacing) {
  if (!(spacing > 0)) throw std::invalid_argument("axis grid: spacing must be > 0");
  if (z_top < 0) return {};
  // A cap, so that a count beyond what a long holds is refused rather than cast.
  if (!(z_top / spacing < 1e7)) {
    char b[120];
    std::snprintf(b, sizeof b, "axis grid: top %g D at spacing %g D: more than 1e7 points", z_top, spacing);
    throw std::invalid_argument(b);
  }
  std::vector<double> z;
  const auto n = static_cast<long>(std::floor(z_top / spacing + 1e-9));
  for (long k = 0; k <= n; ++k) z.push_back(k * spacing);
  return z;
}

double distance_to_wall(const HopperGeometry& hopper, double r, double z) {
  const double s = hopper.angle_deg >= 90 ? 1.0 : std::sin(hopper.angle_deg * std::numbers::pi / 180);
  return (hopper.wall_radius(z) - r) * s;
}

}  // namespace hf::analysis
