#include "eulerian_points.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hf::analysis {

const char* const kAxisNames[kAxisQuantities] = {"speed", "vertical_velocity", "coordination", "solid_fraction"};
const char* const kPlaneNames[kPlaneQuantities] = {"vertical_velocity", "radial_velocity", "speed", "coordination",
                                                   "solid_fraction"};
const char* const kPlaneUnits[kPlaneQuantities] = {"D/time", "D/time", "D/time", "1", "1"};

EulerianPoints::EulerianPoints(const HopperGeometry& hopper, const AnalysisSettings& settings, double z_top)
    : grid(make_half_plane_grid(hopper, settings.half_planes, settings.grid_spacing, settings.grid_points)),
      axis_z(make_axis_grid(z_top, settings.axis_spacing)) {
  for (double th : grid.theta) {
    cos_t.push_back(std::cos(th));
    sin_t.push_back(std::sin(th));
  }
}

double free_surface_height(const Frame& frame, double radius) {
  double top = -std::numeric_limits<double>::infinity();
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (frame.coordination[i] >= 1 && frame.x[i] * frame.x[i] + frame.y[i] * frame.y[i] < r2) top = std::max(top, frame.z[i]);
  return std::isfinite(top) ? top : std::numeric_limits<double>::quiet_NaN();
}

double axis_top(const Frame& first, const HopperGeometry& hopper, const AnalysisSettings& settings) {
  const double z_top = free_surface_height(first, settings.sampler.mls.radius);
  return std::isfinite(z_top) && z_top <= hopper.height ? std::max(z_top, 0.0) : hopper.height;
}

bool possible_axis_end(double z, const HopperGeometry& hopper, const AnalysisSettings& settings) {
  return z >= 0 && z <= hopper.height + settings.axis_spacing;
}

void FrameFields::resize(const EulerianPoints& points) {
  for (auto& a : axis) a.assign(points.n_z(), 0.0f);
  for (auto& a : plane) a.assign(points.n_planes() * points.n_points(), 0.0f);
}

void sample_points(const EulerianSampler& sampler, const EulerianPoints& pts, FrameFields& out) {
  const long n_axis = static_cast<long>(pts.n_z()), n_pts = static_cast<long>(pts.n_points());
  const long n_total = n_axis + static_cast<long>(pts.n_planes()) * n_pts;
  auto f = [](double v) { return static_cast<float>(v); };
#pragma omp for schedule(dynamic, 8)
  for (long j = 0; j < n_total; ++j) {
    if (j < n_axis) {
      const PointValue v = sampler.on_axis_mls(pts.axis_z[j]);
      out.axis[kAxisSpeed][j] = f(std::sqrt(v.vx * v.vx + v.vy * v.vy + v.vz * v.vz));
      out.axis[kAxisVz][j] = f(v.vz);
      out.axis[kAxisCoordination][j] = f(v.coordination);
    } else {
      const long k = j - n_axis, p = k / n_pts, i = k % n_pts;
      const double r = pts.grid.r[i], c = pts.cos_t[p], s = pts.sin_t[p];
      const PointValue v = sampler.at(r * c, r * s, pts.grid.z[i]);
      out.plane[kPlaneVz][k] = f(v.vz);
      out.plane[kPlaneVr][k] = f(v.vx * c + v.vy * s);
      out.plane[kPlaneSpeed][k] = f(std::sqrt(v.vx * v.vx + v.vy * v.vy + v.vz * v.vz));
      out.plane[kPlaneCoordination][k] = f(v.coordination);
      out.plane[kPlaneSolidFraction][k] = f(v.solid_fraction);
    }
  }
}

void sample_axis_solid_fraction(const EulerianSampler& sampler, const EulerianPoints& pts, double axis_spacing,
                                FrameFields& out) {
  const std::vector<double> phi = sampler.axis_solid_fraction(pts.n_z(), axis_spacing);
  std::transform(phi.begin(), phi.end(), out.axis[kAxisSolidFraction].begin(),
                 [](double v) { return static_cast<float>(v); });
}

void load_frame(EulerianSampler& sampler, const Frame& frame, const EulerianPoints& points,
                const AnalysisSettings& settings, FrameFields& out) {
  out.resize(points);
  out.time = frame.time;
  out.surface = static_cast<float>(free_surface_height(frame, settings.sampler.mls.radius));
  sampler.set_frame(frame);
}

void sample_frame(EulerianSampler& sampler, const Frame& frame, const EulerianPoints& points,
                  const AnalysisSettings& settings, FrameFields& out) {
  load_frame(sampler, frame, points, settings, out);
#pragma omp parallel
  sample_points(sampler, points, out);
  sample_axis_solid_fraction(sampler, points, settings.axis_spacing, out);
}

}  // namespace hf::analysis
