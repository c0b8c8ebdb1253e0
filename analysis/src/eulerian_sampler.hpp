#pragma once
#include "frame.hpp"
#include "neighbour_search.hpp"
#include "solid_fraction_kernel.hpp"

namespace hf::analysis {

struct MlsSettings {
  double radius = 5;          // support radius of the weight (unit: D)
  int min_neighbours = 12;    // fewer grains in the support: missing
  double max_offset = 0.3;    // weighted centroid farther than this * radius from the point: missing
                              // (one-sided support: above the free surface, below the outlet, in a corner;
                              // a point on a flat boundary has 0.25)
  double min_rcond = 1e-3;    // reciprocal condition of the scaled moment matrix below this: missing
};

struct SamplerSettings {
  MlsSettings mls;
  double sf_cutoff = 8;  // truncation radius of the solid-fraction kernel (unit: D)
  double sf_sigma = 2;   // its Gaussian width (unit: D)
  double cell_size = 2;  // cell list cell (unit: D)
};

// The Eulerian values at one point; NaN where the moving least squares fit is missing.
struct PointValue {
  double vx, vy, vz, coordination, solid_fraction;
  int neighbours;  // grains in the MLS support
};

// Eulerian transfer of one frame's grains to fixed points.
// Moving least squares with the linear basis [1, dx, dy, dz] and the weight w = (1 - r^2/R^2)^3 (C2 at
// r = R): minimising sum_i w_i (q_i - a . p_i)^2 gives M a = b with M = sum w p p^T, b = sum w p q_i;
// the value at the point (p = [1,0,0,0]) is a_0. A linear field is reproduced exactly.
// Solid fraction: sum_i V_i K(|x - x_i|) with the truncated Gaussian K.
class EulerianSampler {
 public:
  explicit EulerianSampler(const SamplerSettings& settings);
  void set_frame(const Frame& frame);       // builds the cell list and the axis columns
  PointValue at(double x, double y, double z) const;
  PointValue on_axis(double z) const;       // same result as at(0, 0, z), faster
  // MLS only (solid_fraction left NaN): for callers that take the solid fraction from axis_solid_fraction.
  PointValue on_axis_mls(double z) const;
  // Solid fraction at z_k = k * spacing, k = 0..n-1, on the axis, all at once: the Gaussian separates,
  // exp(-(rho^2 + dz^2)/2s^2) = exp(-rho^2/2s^2) exp(-dz^2/2s^2), and along a regular grid the second
  // factor follows the exact recurrence g_{k+1} = g_k q_k, q_{k+1} = q_k exp(-h^2/s^2), so each grain
  // scatters onto the axis points of its chord with two multiplications per point. Runs in parallel
  // (each thread owns a range of heights). Same values as on_axis (exact kernel instead of the table).
  std::vector<double> axis_solid_fraction(std::size_t n, double spacing) const;
  const SamplerSettings& settings() const { return settings_; }

 private:
  SamplerSettings settings_;
  TruncatedGaussianKernel kernel_;
  CellList cells_;
  AxisColumn axis_mls_, axis_sf_;
};

}  // namespace hf::analysis
