#pragma once
#include <vector>

#include "analysis_settings.hpp"
#include "eulerian_sampler.hpp"
#include "frame.hpp"
#include "hopper_geometry.hpp"
#include "sampling_grid.hpp"

namespace hf::analysis {

// Quantities of the Eulerian fields, in the order of the series arrays.
enum AxisQuantity { kAxisSpeed, kAxisVz, kAxisCoordination, kAxisSolidFraction, kAxisQuantities };
enum PlaneQuantity { kPlaneVz, kPlaneVr, kPlaneSpeed, kPlaneCoordination, kPlaneSolidFraction, kPlaneQuantities };
extern const char* const kAxisNames[kAxisQuantities];    // "speed", "vertical_velocity", ...
extern const char* const kPlaneNames[kPlaneQuantities];  // "vertical_velocity", "radial_velocity", ...
extern const char* const kPlaneUnits[kPlaneQuantities];

// The fixed points of the Eulerian transfer: the 8 half-planes and the axis from the outlet to
// z_top (the free surface of the window's first sample, at most H).
struct EulerianPoints {
  HalfPlaneGrid grid;
  std::vector<double> axis_z;
  std::vector<double> cos_t, sin_t;  // of each half-plane's azimuth
  EulerianPoints(const HopperGeometry& hopper, const AnalysisSettings& settings, double z_top);
  std::size_t n_z() const { return axis_z.size(); }
  std::size_t n_planes() const { return grid.theta.size(); }
  std::size_t n_points() const { return grid.size(); }
};

// The free surface near the axis: the highest grain in contact (coordination >= 1) within
// `radius` of the axis; grains in free flight do not count. NaN when there is none.
double free_surface_height(const Frame& frame, double radius);
// The top of the axis grid for a window whose first sample is `first`: the free surface near the
// axis, kept within [0, H] so that the axis has a point (H when there is no surface).
double axis_top(const Frame& first, const HopperGeometry& hopper, const AnalysisSettings& settings);
// Whether `z` can be the last point of an axis the sampler made: in [0, H] up to the grid's
// rounding (n * spacing can pass H by an ulp), so one spacing more. A recorded axis' points
// carry no checksum; the reader rebuilds them from this point and compares.
bool possible_axis_end(double z, const HopperGeometry& hopper, const AnalysisSettings& settings);

// One sample of the fields at every point. Recorded in single precision, whether computed from
// a run's frames or during the run (in-situ): both give the same bits, and the values are
// smoothed over 5 D, far coarser than float's 1e-7.
struct FrameFields {
  double time = 0;
  float surface = 0;
  std::vector<float> axis[kAxisQuantities];    // [n_z]
  std::vector<float> plane[kPlaneQuantities];  // [n_planes * n_points], plane-major
  void resize(const EulerianPoints& points);
};

// Gives the sampler the frame's grains and `out` its time and surface (arrays sized for the points).
void load_frame(EulerianSampler& sampler, const Frame& frame, const EulerianPoints& points,
                const AnalysisSettings& settings, FrameFields& out);
// The MLS values at every point of `points` (axis solid fraction excepted) for the frame the
// sampler holds. An orphaned `omp for`: called by every thread of a parallel region it shares
// the points among them (dynamic schedule), alone it runs them all.
void sample_points(const EulerianSampler& sampler, const EulerianPoints& points, FrameFields& out);
// The axis solid fraction (its own parallel region) and the surface; call outside a parallel region.
void sample_axis_solid_fraction(const EulerianSampler& sampler, const EulerianPoints& points, double axis_spacing,
                                FrameFields& out);
// Both, for a caller with nothing to overlap them with: set_frame, then every point in parallel.
void sample_frame(EulerianSampler& sampler, const Frame& frame, const EulerianPoints& points,
                  const AnalysisSettings& settings, FrameFields& out);

}  // namespace hf::analysis
