#include "bench/packing_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "broadphase/cell_list_broadphase.hpp"
#include "sim/space_filling_order.hpp"

namespace hf::bench {

namespace {

// splitmix64: small, fast, the same everywhere.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {  // Box-Muller
    const double u = 1.0 - uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * uniform());
  }
};

// Spheres registered in every cell their bounding box touches, so that a
// trial sphere needs only the cells of its own box.
struct PlacementGrid {
  double cell;
  int dim;
  std::vector<std::vector<std::uint32_t>> cells;
  PlacementGrid(double c, double side) : cell(c), dim(static_cast<int>(std::ceil(side / c)) + 1),
                                         cells(static_cast<std::size_t>(dim) * dim * dim) {}
  int index(double v) const { return std::clamp(static_cast<int>(std::floor(v / cell)), 0, dim - 1); }
  template <class F>
  bool for_each_cell(const Vec3& x, double r, F&& f) const {
    const int x0 = index(x.x() - r), x1 = index(x.x() + r), y0 = index(x.y() - r), y1 = index(x.y() + r),
              z0 = index(x.z() - r), z1 = index(x.z() + r);
    for (int k = z0; k <= z1; ++k)
      for (int j = y0; j <= y1; ++j)
        for (int i = x0; i <= x1; ++i)
          if (!f((static_cast<std::size_t>(k) * dim + j) * dim + i)) return false;
    return true;
  }
};

}  // namespace

Packing dense_packing(std::size_t n, double cov, std::uint64_t seed) {
  if (!(cov >= 0 && cov <= 2)) throw std::invalid_argument("packing cov must be in [0, 2]");
  Rng rng{seed};
  std::vector<double> d(n, 1.0);
  if (cov > 0) {
    const double s2 = std::log1p(cov * cov), s = std::sqrt(s2), mu = -0.5 * s2;
    for (auto& v : d) do v = std::exp(mu + s * rng.normal()); while (v < kMinPackingDiameter);
  }
  std::sort(d.begin(), d.end(), std::greater<>());
  double volume = 0;
  for (double v : d) volume += std::numbers::pi / 6 * v * v * v;

  // Random sequential addition, then overlap relaxation: a sphere that finds
  // no free spot in kTries keeps its last (overlapping) one, and sweeps over
  // all overlapping pairs push each pair apart along its line of centres
  // (Gauss-Seidel, in a fixed order) until the largest overlap is below
  // kOverlapTolerance of the pair's radius sum.
  constexpr double kTargetFraction = 0.5;
  constexpr int kTries = 30;
  constexpr int kMaxSweeps = 2000;
  const double side = std::cbrt(volume / kTargetFraction);
  PlacementGrid grid(1.0, side);
  std::vector<Vec3> x;
  x.reserve(n);
  std::vector<double> r(n);
  for (std::size_t k = 0; k < n; ++k) r[k] = 0.5 * d[k];
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 c;
    for (int t = 0; t < kTries; ++t) {
      c = Vec3(r[k] + (side - 2 * r[k]) * rng.uniform(), r[k] + (side - 2 * r[k]) * rng.uniform(),
               r[k] + (side - 2 * r[k]) * rng.uniform());
      const bool free = grid.for_each_cell(c, r[k], [&](std::size_t cell) {
        for (auto o : grid.cells[cell]) {
          const double reach = r[k] + r[o];
          if ((x[o] - c).squaredNorm() < reach * reach) return false;
        }
        return true;
      });
      if (free) break;
    }
    grid.for_each_cell(c, r[k], [&](std::size_t cell) {
      grid.cells[cell].push_back(static_cast<std::uint32_t>(k));
      return true;
    });
    x.push_back(c);
  }

  CellListBroadphase cells;
  std::vector<CandidatePair> pairs;
  const std::vector<std::uint32_t> ids(n, 0);
  auto clamp_to_box = [&](std::size_t k) {
    for (int a = 0; a < 3; ++a) x[k][a] = std::clamp(x[k][a], r[k], side - r[k]);
  };
  // Pairs within a margin, searched again only when some sphere has moved half of it (Verlet).
  constexpr double kMargin = 0.1;
  std::vector<Vec3> searched_at;
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double moved2 = std::numeric_limits<double>::infinity();
    if (!searched_at.empty()) {
      moved2 = 0;
      for (std::size_t k = 0; k < n; ++k) moved2 = std::max(moved2, (x[k] - searched_at[k]).squaredNorm());
    }
    if (moved2 > 0.25 * kMargin * kMargin) {
      cells.find_pairs({x, r, ids, 0.5 * kMargin}, pairs);
      searched_at = x;
    }
    double worst = 0;
    for (const auto& p : pairs) {
      const Vec3 dx = x[p.i] - x[p.j];
      const double reach = r[p.i] + r[p.j];
      const double dist2 = dx.squaredNorm();
      if (dist2 >= reach * reach) continue;
      const double dist = std::sqrt(dist2);
      const double overlap = reach - dist;
      worst = std::max(worst, overlap / reach);
      const Vec3 nrm = dist > 0 ? Vec3(dx / dist) : Vec3(1, 0, 0);
      // Push by slightly more than the overlap (1.1), shared by volume: small spheres move more.
      const double vi = r[p.i] * r[p.i] * r[p.i], vj = r[p.j] * r[p.j] * r[p.j];
      const double push = 1.1 * overlap;
      x[p.i] += nrm * (push * vj / (vi + vj));
      x[p.j] -= nrm * (push * vi / (vi + vj));
      clamp_to_box(p.i);
      clamp_to_box(p.j);
    }
    if (worst < kOverlapTolerance) break;
    if (sweep + 1 == kMaxSweeps)
      throw std::runtime_error("dense_packing: overlaps did not relax (largest " + std::to_string(worst) + ")");
  }

  Packing p;
  for (std::size_t k = 0; k < n; ++k) p.grains.add(x[k], d[k]);
  p.grains.permute(morton_order(p.grains.position, 1.0));
  // Ids follow the new slot order, as if the sample had been generated in it.
  for (std::size_t k = 0; k < n; ++k) p.grains.id[k] = static_cast<std::uint32_t>(k);
  p.box_min = Vec3::Zero();
  p.box_max = Vec3::Constant(side);
  p.volume_fraction = volume / (side * side * side);
  return p;
}

}  // namespace hf::bench
