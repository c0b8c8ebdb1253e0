#pragma once
// The layout of the in-situ record /eulerian (docs/ANALYSIS.md "In-situ record") in one place:
// what the run's sampler creates (in_situ_sampler.cpp) and read_eulerian_record expects. A row's
// fields are appended in the layout's order: surface, the axis quantities, the half-plane
// quantities.
//   /eulerian            attributes: the sampling settings (as analysis.h5's /settings), the
//                        grid spacing, version; series_fields (series_group.hpp)
//   /eulerian/time       [n_t] float64
//   /eulerian/surface    [n_t] float32     free surface near the axis
//   /eulerian/axis/<q>   [n_t, n_z] float32      q: speed, vertical_velocity, coordination, solid_fraction
//   /eulerian/halfplane/<q> [n_t, n_planes, n_pts] float32   q: vertical_velocity, radial_velocity,
//                                                            speed, coordination, solid_fraction
//   /eulerian/axis_z, /eulerian/grid/{r,z,ir,iz,theta}  float64 constants
#include "analysis_settings.hpp"
#include "eulerian_points.hpp"
#include "io/series_group.hpp"

namespace hf::analysis {

inline constexpr const char* kEulerianGroup = "/eulerian";

SeriesLayout eulerian_layout(const EulerianPoints& points, const AnalysisSettings& settings);

// The top a recorded axis (/eulerian/axis_z) was made from, for rebuilding its points: its last
// point, and for an empty axis (its first sample's free surface was below the outlet) a top
// below 0, which makes the same empty axis.
double recorded_axis_top(const std::vector<double>& axis_z);

}  // namespace hf::analysis
