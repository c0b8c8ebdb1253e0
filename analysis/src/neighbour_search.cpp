#include "neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hf::analysis {

void SortedGrains::resize(std::size_t n) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &coordination, &volume}) v->resize(n);
}

void SortedGrains::copy_from(const Frame& f, std::size_t dst, std::size_t src) {
  x[dst] = f.x[src];
  y[dst] = f.y[src];
  z[dst] = f.z[src];
  vx[dst] = f.vx[src];
  vy[dst] = f.vy[src];
  vz[dst] = f.vz[src];
  coordination[dst] = f.coordination[src];
  volume[dst] = f.volume[src];
}

void CellList::build(const Frame& frame, double cell_size) {
  const std::size_t n = frame.size();
  grains_.resize(n);
  if (n == 0) {
    nx_ = ny_ = nz_ = 0;
    start_.assign(1, 0);
    return;
  }
  const auto [xmin, xmax] = std::minmax_element(frame.x.begin(), frame.x.end());
  const auto [ymin, ymax] = std::minmax_element(frame.y.begin(), frame.y.end());
  const auto [zmin, zmax] = std::minmax_element(frame.z.begin(), frame.z.end());
  ox_ = *xmin;
  oy_ = *ymin;
  oz_ = *zmin;
  inv_cell_ = 1.0 / cell_size;
  // The cell count capped in doubles, before it becomes an int.
  auto extent = [&](double lo, double hi) {
    return static_cast<int>(std::clamp(std::floor((hi - lo) * inv_cell_) + 1, 1.0, double{kMaxCells}));
  };
  nx_ = extent(*xmin, *xmax);
  ny_ = extent(*ymin, *ymax);
  nz_ = extent(*zmin, *zmax);
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_ * nz_;
  std::vector<std::uint32_t> cell(n);
  start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = clamp_x(cell_coord(frame.x[i], ox_));
    const int cy = clamp(cell_coord(frame.y[i], oy_), ny_);
    const int cz = clamp(cell_coord(frame.z[i], oz_), nz_);
    cell[i] = static_cast<std::uint32_t>(cx + static_cast<std::size_t>(nx_) * (cy + static_cast<std::size_t>(ny_) * cz));
    ++start_[cell[i] + 1];
  }
  std::partial_sum(start_.begin(), start_.end(), start_.begin());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) grains_.copy_from(frame, fill[cell[i]]++, i);
}

void AxisColumn::build(const Frame& frame, double radius) {
  std::vector<std::uint32_t> keep;
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (frame.x[i] * frame.x[i] + frame.y[i] * frame.y[i] < r2) keep.push_back(static_cast<std::uint32_t>(i));
  std::sort(keep.begin(), keep.end(), [&](std::uint32_t a, std::uint32_t b) { return frame.z[a] < frame.z[b]; });
  grains_.resize(keep.size());
  for (std::size_t k = 0; k < keep.size(); ++k) grains_.copy_from(frame, k, keep[k]);
}

std::size_t AxisColumn::lower(double z) const {
  return static_cast<std::size_t>(std::lower_bound(grains_.z.begin(), grains_.z.end(), z) - grains_.z.begin());
}

}  // namespace hf::analysis
