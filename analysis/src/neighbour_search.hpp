#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "frame.hpp"

namespace hf::analysis {

// The grain fields the Eulerian transfer uses, in the order of a neighbour structure, so that a
// query walks contiguous memory.
struct SortedGrains {
  std::vector<double> x, y, z, vx, vy, vz, coordination, volume;
  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  void copy_from(const Frame& f, std::size_t dst, std::size_t src);
};

// Uniform cell list over one frame (cells indexed x fastest), rebuilt per frame. A query visits the
// cells of the sphere's bounding box as one contiguous span of grains per (y, z) row of cells.
class CellList {
 public:
  void build(const Frame& frame, double cell_size);
  const SortedGrains& grains() const { return grains_; }

  // Rows whose y-z extent lies beyond the radius are skipped, and each row is cut to the chord of the
  // sphere, so that the candidates are close to the ball rather than its bounding cube.
  template <class F>
  void for_each_span(double px, double py, double pz, double radius, F&& visit) const {
    if (grains_.size() == 0) return;
    const int y0 = clamp(cell_coord(py - radius, oy_), ny_), y1 = clamp(cell_coord(py + radius, oy_), ny_);
    const int z0 = clamp(cell_coord(pz - radius, oz_), nz_), z1 = clamp(cell_coord(pz + radius, oz_), nz_);
    const double cell = 1.0 / inv_cell_, r2 = radius * radius;
    for (int iz = z0; iz <= z1; ++iz) {
      const double lo_z = oz_ + iz * cell, hi_z = lo_z + cell;
      const double dz = pz < lo_z ? lo_z - pz : (pz > hi_z ? pz - hi_z : 0.0);
      for (int iy = y0; iy <= y1; ++iy) {
        const double lo_y = oy_ + iy * cell, hi_y = lo_y + cell;
        const double dy = py < lo_y ? lo_y - py : (py > hi_y ? py - hi_y : 0.0);
        const double rest = r2 - dy * dy - dz * dz;
        if (rest < 0 && !(iy == 0 || iy == ny_ - 1 || iz == 0 || iz == nz_ - 1)) continue;
        const double hx = std::sqrt(rest > 0 ? rest : r2);  // edge rows also hold grains clamped into them
        const int x0 = clamp_x(cell_coord(px - hx, ox_)), x1 = clamp_x(cell_coord(px + hx, ox_));
        const std::size_t row = static_cast<std::size_t>(nx_) * (iy + static_cast<std::size_t>(ny_) * iz);
        const std::uint32_t b = start_[row + x0], e = start_[row + x1 + 1];
        if (b < e) visit(b, e);
      }
    }
  }

 private:
  // In doubles first: a grain or a point far outside the grid is a cell far outside it, not an
  // int out of range (clamped to the grid's edge row anyway).
  int cell_coord(double v, double origin) const {
    const double c = std::floor((v - origin) * inv_cell_);
    return !(c > -1) ? -1 : (c > kMaxCells ? kMaxCells : static_cast<int>(c));  // NaN too: -1
  }
  int clamp_x(int c) const { return c < 0 ? 0 : (c >= nx_ ? nx_ - 1 : c); }
  static int clamp(int c, int n) { return c < 0 ? 0 : (c >= n ? n - 1 : c); }

  static constexpr int kMaxCells = 4096;  // per axis: a stray grain far away must not make the grid explode
  SortedGrains grains_;
  std::vector<std::uint32_t> start_;  // prefix offsets, one per cell plus one
  double ox_ = 0, oy_ = 0, oz_ = 0, inv_cell_ = 1;
  int nx_ = 0, ny_ = 0, nz_ = 0;
};

// The grains within `radius` of the z axis, sorted by z: a point on the axis sees one span.
class AxisColumn {
 public:
  void build(const Frame& frame, double radius);
  const SortedGrains& grains() const { return grains_; }
  template <class F>
  void for_each_span(double z, double half_height, F&& visit) const {
    const auto b = lower(z - half_height), e = lower(z + half_height);
    if (b < e) visit(static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e));
  }

 private:
  std::size_t lower(double z) const;
  SortedGrains grains_;
};

}  // namespace hf::analysis
