#pragma once
// The in-situ Eulerian record (output.eulerian = on): at every output.interval in the window, the
// run samples the analysis grid as `hopperflow analyze` would sample its frames, through the same
// code (eulerian_points.hpp, default analysis settings), and appends one row to /eulerian of
// run.h5. Layout (docs/ANALYSIS.md "In-situ record"):
//   /eulerian            attributes: the sampling settings (as analysis.h5's /settings), the
//                        grid spacing, version; series_fields (series_group.hpp)
//   /eulerian/time       [n_t] float64
//   /eulerian/surface    [n_t] float32     free surface near the axis
//   /eulerian/axis/<q>   [n_t, n_z] float32      q: speed, vertical_velocity, coordination, solid_fraction
//   /eulerian/halfplane/<q> [n_t, n_planes, n_pts] float32   q: vertical_velocity, radial_velocity,
//                                                            speed, coordination, solid_fraction
//   /eulerian/axis_z, /eulerian/grid/{r,z,ir,iz,theta}  float64 constants
// The grains are given to the sampler as a frame of output.precision in id order would give them
// to `hopperflow analyze`, so both paths sample the same numbers and record the same bits.
#include <memory>

#include "analysis_settings.hpp"
#include "sim/run_driver.hpp"

namespace hf::analysis {

inline constexpr const char* kEulerianGroup = "/eulerian";

// The settings the in-situ record samples with (the analysis defaults).
AnalysisSettings in_situ_settings();

// For RunRequest::observers: the sampler when output.eulerian = on, else null.
std::unique_ptr<DischargeObserver> make_in_situ_sampler(const ObserverContext& context);

}  // namespace hf::analysis
