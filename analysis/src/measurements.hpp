#pragma once
#include "analysis_result.hpp"
#include "analysis_settings.hpp"
#include "eulerian_pass.hpp"
#include "hopper_geometry.hpp"
#include "run_file.hpp"

namespace hf::analysis {

// The measurements of PAPER_METHODS.md, each filling its part of the result from the Eulerian series.
// They run in this order; later ones read what earlier ones stored.

// Periods and probe resolved from the series, shared by the measurements.
struct ProbeContext {
  double dt = 0;                 // sampling interval
  double window_length = 0;      // time from the first to the last frame of the window
  std::size_t probe_index = 0;   // axis index of the probe
  double probe_z = 0;
  // Periods at the probe; NaN unless the status is "periodic" (period_detection.hpp).
  double period_velocity = 0, period_coordination = 0, period_solid_fraction = 0;
  double stack_period = 0;       // the period the stacking uses (velocity's, else coordination's)
  int stack_bins = 0, stack_periods = 0;  // stack_periods: what the window holds, at most those asked
};

// The autocorrelation's longest lag in samples for the window's frame times (sorted): half the window,
// or --max-lag when it is not longer; otherwise std::invalid_argument naming the option, its value and
// the accepted range.
std::size_t longest_lag(double max_lag, const std::vector<double>& times);

// Half-plane time mean/std maps (averaged over the half-planes), axis mean/std/COV profiles,
// normalised space-time diagrams, body means.
void measure_mean_fields(const EulerianSeries& s, const HopperGeometry& hopper, const AnalysisSettings& settings,
                         AnalysisResult& out);

// Autocorrelation maps A(dt, z) up to half the window (or --max-lag), period profiles, the probe's
// periods with their status and noise band, A(T, z) and band(T, z), A(dt) and its band at the probe,
// onset heights. Returns the probe context.
ProbeContext measure_periodicity(const EulerianSeries& s, const AnalysisSettings& settings, AnalysisResult& out);

// Stacked waveforms at the probe (axis) and at the off-axis point, the velocity-coordination lag,
// stacked fields over one cycle on the half-plane.
void measure_stacking(const EulerianSeries& s, const HopperGeometry& hopper, const AnalysisSettings& settings,
                      const ProbeContext& probe, AnalysisResult& out);

// Arrival-time maps of the stacked velocity maximum and minimum, their gradients (direction and speed of
// propagation), and the stacked signals along the axis (vertical line) and along a radial line.
void measure_propagation(const EulerianSeries& s, const AnalysisSettings& settings, const ProbeContext& probe,
                         AnalysisResult& out);

// Discharge curve (fraction passed) and the linear fit of the passed mass.
void measure_discharge(const RunFile& run, const AnalysisSettings& settings, AnalysisResult& out);

}  // namespace hf::analysis
