#include "broadphase/cell_list_broadphase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hf {

namespace {
// More levels than this stop paying: a grain searches every coarser level.
constexpr std::size_t kMaxLevels = 8;
// A level's grid is capped at this many cells per grain (plus a constant), so
// that sparse samples (a discharge spread over a tall hopper) do not allocate
// a mostly empty grid; wider cells are always correct, only slower.
constexpr double kMaxCellsPerGrain = 4.0;

std::int64_t clamp_index(double v, std::int64_t dim) {
  const double c = std::floor(v);
  if (c < 0) return 0;
  if (c >= static_cast<double>(dim)) return dim - 1;
  return static_cast<std::int64_t>(c);
}
}  // namespace

void CellListBroadphase::bin(Level& L, const GrainBounds& g, const std::vector<std::uint32_t>& slots) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  double max_half = 0;
  for (auto s : slots) {
    lo = lo.cwiseMin(g.position[s]);
    hi = hi.cwiseMax(g.position[s]);
    max_half = std::max(max_half, g.radius[s] + g.pad);
  }
  L.max_half = max_half;
  L.origin = lo;
  const Vec3 extent = hi - lo;
  const double limit = kMaxCellsPerGrain * static_cast<double>(slots.size()) + 64.0;
  for (;;) {
    double cells = 1;
    for (int a = 0; a < 3; ++a) {
      L.dims[a] = static_cast<std::int64_t>(std::floor(extent[a] / L.cell)) + 1;
      cells *= static_cast<double>(L.dims[a]);
    }
    if (cells <= limit) break;
    L.cell *= std::max(1.01, std::cbrt(cells / limit));
  }
  const std::size_t ncells = static_cast<std::size_t>(L.dims[0] * L.dims[1] * L.dims[2]);
  const double inv = 1.0 / L.cell;

  L.cell_start.assign(ncells + 1, 0);
  cell_of_.resize(slots.size());
  for (std::size_t k = 0; k < slots.size(); ++k) {
    const Vec3 u = (g.position[slots[k]] - L.origin) * inv;
    const std::int64_t c = (clamp_index(u.z(), L.dims[2]) * L.dims[1] + clamp_index(u.y(), L.dims[1])) * L.dims[0] +
                           clamp_index(u.x(), L.dims[0]);
    cell_of_[k] = static_cast<std::uint32_t>(c);
    ++L.cell_start[c + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) L.cell_start[c + 1] += L.cell_start[c];
  L.members.resize(slots.size());
  std::vector<std::uint32_t> fill(L.cell_start.begin(), L.cell_start.end() - 1);
  for (std::size_t k = 0; k < slots.size(); ++k) L.members[fill[cell_of_[k]]++] = slots[k];
}

void CellListBroadphase::find_pairs(const GrainBounds& g, std::vector<CandidatePair>& out) {
  out.clear();
  const std::size_t n = g.position.size();
  levels_used_ = 0;
  if (n < 2) return;

  double hmax = 0, hmin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const double h = g.radius[k] + g.pad;
    hmax = std::max(hmax, h);
    hmin = std::min(hmin, h);
  }
  const std::size_t nlev =
      std::min(kMaxLevels, static_cast<std::size_t>(std::floor(std::log2(hmax / hmin))) + 1);
  if (levels_.size() < nlev) levels_.resize(nlev);
  slots_of_level_.resize(nlev);
  for (auto& s : slots_of_level_) s.clear();

  // Level L's cells are 2 hmax / 2^L wide; a grain goes to the finest level whose cells hold its box.
  level_of_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double h = g.radius[k] + g.pad;
    std::size_t lev = std::min(nlev - 1, static_cast<std::size_t>(std::floor(std::log2(hmax / h))));
    while (lev > 0 && std::ldexp(2 * hmax, -static_cast<int>(lev)) < 2 * h) --lev;
    level_of_[k] = static_cast<std::uint8_t>(lev);
    slots_of_level_[lev].push_back(static_cast<std::uint32_t>(k));
  }
  for (std::size_t lev = 0; lev < nlev; ++lev) {
    levels_[lev].cell = std::ldexp(2 * hmax, -static_cast<int>(lev));
    if (!slots_of_level_[lev].empty()) bin(levels_[lev], g, slots_of_level_[lev]);
  }
  levels_used_ = nlev;

  // Each grain searches its own level (partners of a higher slot only, so each
  // pair once) and every coarser level (all partners there are bigger).
  for (std::size_t a = 0; a < n; ++a) {
    const Vec3 xa = g.position[a];
    const double ha = g.radius[a] + g.pad;
    const std::size_t la = level_of_[a];
    for (std::size_t lev = 0; lev <= la; ++lev) {
      if (slots_of_level_[lev].empty()) continue;
      const Level& L = levels_[lev];
      const double reach = ha + L.max_half;
      const double inv = 1.0 / L.cell;
      std::int64_t lo[3], hi[3];
      bool outside = false;
      for (int ax = 0; ax < 3; ++ax) {
        const double u0 = (xa[ax] - reach - L.origin[ax]) * inv;
        const double u1 = (xa[ax] + reach - L.origin[ax]) * inv;
        if (u1 < 0 || u0 >= static_cast<double>(L.dims[ax])) outside = true;
        lo[ax] = clamp_index(u0, L.dims[ax]);
        hi[ax] = clamp_index(u1, L.dims[ax]);
      }
      if (outside) continue;
      const bool same = lev == la;
      for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
        for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
          const std::int64_t row = (z * L.dims[1] + y) * L.dims[0];
          const std::uint32_t begin = L.cell_start[row + lo[0]], end = L.cell_start[row + hi[0] + 1];
          for (std::uint32_t m = begin; m < end; ++m) {
            const std::uint32_t b = L.members[m];
            if (same && b <= a) continue;
            const double reach_ab = ha + g.radius[b] + g.pad;
            const Vec3 d = (g.position[b] - xa).cwiseAbs();
            if (d.x() < reach_ab && d.y() < reach_ab && d.z() < reach_ab)
              out.push_back(a < b ? CandidatePair{static_cast<std::uint32_t>(a), b}
                                  : CandidatePair{b, static_cast<std::uint32_t>(a)});
          }
        }
    }
  }
}

std::size_t CellListBroadphase::memory_bytes() const {
  std::size_t bytes = level_of_.capacity() + cell_of_.capacity() * sizeof(std::uint32_t);
  for (const auto& L : levels_)
    bytes += (L.cell_start.capacity() + L.members.capacity()) * sizeof(std::uint32_t);
  for (const auto& s : slots_of_level_) bytes += s.capacity() * sizeof(std::uint32_t);
  return bytes;
}

}  // namespace hf
