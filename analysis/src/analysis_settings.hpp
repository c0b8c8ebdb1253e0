#pragma once
#include <cstddef>
#include <functional>
#include <limits>
#include <string>

#include "eulerian_sampler.hpp"

namespace hf::analysis {

// Every choice of the analysis, with its default, in one place (the command's --help repeats them).
struct AnalysisSettings {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

  SamplerSettings sampler;            // MLS radius 5 D, solid-fraction cut-off 8 D, sigma 2 D
  int half_planes = 8;                // vertical half-planes, 360/n degrees apart
  double grid_spacing = 0;            // half-plane grid spacing (D); 0: chosen for `grid_points`
  int grid_points = 330;              // wanted points per half-plane when grid_spacing = 0
  double axis_spacing = 0.01;         // axis sampling (D)
  double window_start = kUnset;       // observation window (time units); unset: /config output.window_start
  double window_end = kUnset;         //                                     unset: /config output.window_end
  double probe_z = 40;                // probe height on the axis (D)
  double probe_below_surface = kUnset;// if set: probe this far below the mean free surface (D)
  double probe_r = kUnset;            // radius of the off-axis stacking point (D); unset: r_wall(probe_z)/2
  double max_lag = kUnset;            // longest autocorrelation lag (time units); unset: half the window
  double periodic_threshold = 0.5;    // A(T, z) at or above (and above its noise band): periodic; also
                                      // the stacking-coherence threshold
  int stack_periods = 10;             // periods stacked
  int stack_bins = 0;                 // phase bins per period; 0: T/dt rounded (at least 16)
  double discharge_fit_start = 1.0;   // discharge fit from this time (time units after the opening)
  double discharge_fit_end = kUnset;  // ... to this time; unset: end of the record
  double discharge_fit_max_fraction = 0.8;  // ... and while less than this fraction has passed
  double body_margin = 5;             // "body" of the hopper: this far (D) from wall, outlet and free surface
  int threads = 0;                    // OpenMP threads; 0: OpenMP's default
  std::string source = "auto";        // fields from: frames, eulerian (the in-situ record), auto (the record if any)
  // Called after each frame with (frames done, frames total); the command prints rate and ETA.
  std::function<void(std::size_t, std::size_t)> progress;
};

}  // namespace hf::analysis
