#pragma once
#include <vector>

#include "hopper_geometry.hpp"

namespace hf::analysis {

// Fixed points of one vertical half-plane (r >= 0 along direction theta), shared by all half-planes:
// r = i_r * spacing, z = (i_z + 1/2) * spacing, kept when strictly inside the cone (0 < z < H, r < r_wall).
struct HalfPlaneGrid {
  double spacing = 0;
  std::vector<double> r, z;         // one entry per point
  std::vector<int> ir, iz;          // integer grid coordinates, for maps and finite differences
  std::vector<double> theta;        // azimuth of each half-plane (radians), 2 pi k / n_planes
  int n_r = 0, n_z = 0;             // extent of the integer grid
  std::size_t size() const { return r.size(); }
  int index_of(int i_r, int i_z) const;  // point index or -1
};

// spacing <= 0: chosen so that each half-plane holds about `target_points` points.
HalfPlaneGrid make_half_plane_grid(const HopperGeometry& hopper, int n_planes, double spacing, int target_points);

// The axis r = 0 from the outlet (z = 0) up to z_top, every `spacing`.
std::vector<double> make_axis_grid(double z_top, double spacing);

// Perpendicular distance from (r, z) inside the hopper to the conical wall.
double distance_to_wall(const HopperGeometry& hopper, double r, double z);

}  // namespace hf::analysis
