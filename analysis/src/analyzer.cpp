#include "analyzer.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/log.hpp"
#include "core/version.hpp"
#include "eulerian_record.hpp"
#include "measurements.hpp"
#include "sampling_settings.hpp"

namespace hf::analysis {
namespace {

std::string text(double v) { return settings_text(v); }

void require(bool ok, const std::string& option, double value, const std::string& range) {
  if (!ok) throw std::invalid_argument(option + " = " + text(value) + ": accepted range " + range);
}

void validate(const AnalysisSettings& s) {
  require(s.sampler.mls.radius > 0, "--mls-radius", s.sampler.mls.radius, "(0, inf) D");
  require(s.sampler.mls.min_neighbours >= 4, "--mls-min-neighbours", s.sampler.mls.min_neighbours, "[4, inf)");
  require(s.sampler.mls.max_offset > 0 && s.sampler.mls.max_offset <= 1, "--mls-max-offset", s.sampler.mls.max_offset, "(0, 1]");
  require(s.sampler.sf_cutoff > 0, "--sf-cutoff", s.sampler.sf_cutoff, "(0, inf) D");
  require(s.sampler.sf_sigma > 0, "--sf-sigma", s.sampler.sf_sigma, "(0, inf) D");
  require(s.half_planes >= 1 && s.half_planes <= 360, "--half-planes", s.half_planes, "[1, 360]");
  require(s.grid_spacing >= 0, "--grid-spacing", s.grid_spacing, "[0, inf) D (0: automatic)");
  require(s.grid_points >= 4, "--grid-points", s.grid_points, "[4, inf)");
  require(s.axis_spacing > 0, "--axis-spacing", s.axis_spacing, "(0, inf) D");
  require(!std::isfinite(s.max_lag) || s.max_lag > 0, "--max-lag", s.max_lag, "(0, half the window] time units");
  require(s.periodic_threshold > -1 && s.periodic_threshold < 1, "--periodic-threshold", s.periodic_threshold, "(-1, 1)");
  require(s.stack_periods >= 1, "--stack-periods", s.stack_periods, "[1, inf)");
  require(s.stack_bins >= 0, "--stack-bins", s.stack_bins, "[0, inf) (0: automatic)");
  require(s.body_margin >= 0, "--body-margin", s.body_margin, "[0, inf) D");
  require(s.threads >= 0, "--threads", s.threads, "[0, inf)");
  if (s.source != "auto" && s.source != "frames" && s.source != "eulerian")
    throw std::invalid_argument("--source = " + s.source + ": accepted: auto, frames, eulerian");
  require(!std::isfinite(s.probe_below_surface) || s.probe_below_surface >= 0, "--probe-below-surface",
          s.probe_below_surface, "[0, inf) D");
}

std::map<std::string, std::string> settings_record(const AnalysisSettings& s, double ws, double we) {
  std::map<std::string, std::string> r = sampling_settings_record(s);
  r.insert({{"window_start", text(ws)},
            {"window_end", text(we)},
            {"probe_z", text(s.probe_z)},
            {"probe_below_surface", text(s.probe_below_surface)},
            {"probe_r", text(s.probe_r)},
            {"max_lag", text(s.max_lag)},
            {"periodic_threshold", text(s.periodic_threshold)},
            {"stack_periods", text(s.stack_periods)},
            {"stack_bins", text(s.stack_bins)},
            {"discharge_fit_start", text(s.discharge_fit_start)},
            {"discharge_fit_end", text(s.discharge_fit_end)},
            {"discharge_fit_max_fraction", text(s.discharge_fit_max_fraction)},
            {"body_margin", text(s.body_margin)},
            {"analysis_version", version()}});
  return r;
}

// The Eulerian fields of the window: from the run's in-situ record (--source eulerian, or auto
// when it has one) or from its frames.
EulerianSeries eulerian_series(const RunFile& run, const HopperGeometry& hopper, double ws, double we,
                               const AnalysisSettings& settings) {
  const bool record = has_eulerian_record(run);
  if (settings.source == "eulerian" && !record)
    throw std::invalid_argument("--source eulerian: " + run.path() +
                                " has no in-situ record /eulerian (output.eulerian = on); accepted: frames, auto");
  if (record && settings.source != "frames") {
    EulerianSeries s = read_eulerian_record(run, hopper, ws, we, settings);
    if (s.n_t() < 4)
      throw std::invalid_argument("window [" + text(ws) + ", " + text(we) + "] holds " + std::to_string(s.n_t()) +
                                  " samples of the in-situ record (at least 4 needed)");
    longest_lag(settings.max_lag, s.time);
    return s;
  }
  const auto frames = frames_in_window(run, ws, we);
  if (frames.size() < 4) {
    std::string range = run.frames().empty() ? "no frames"
                                             : "frames span [" + text(run.frames().front().time) + ", " + text(run.frames().back().time) + "]";
    throw std::invalid_argument("window [" + text(ws) + ", " + text(we) + "] holds " + std::to_string(frames.size()) +
                                " frames (at least 4 needed); the run's " + range);
  }
  std::vector<double> times;
  for (std::size_t f : frames) times.push_back(run.frames()[f].time);
  longest_lag(settings.max_lag, times);  // a bad --max-lag is refused before the long pass, not after it
  return run_eulerian_pass(run, hopper, frames, settings);
}

// Where a run that did not reach its time.duration stopped: the last discharge record (written
// at every output.discharge_interval up to the end, and flushed with the frames and the in-situ
// record), NaN for a run that ran to its end or whose file does not say how long it was to run.
double run_stopped_at(const RunFile& run) {
  const DischargeRecord d = run.discharge();
  const double duration = run.config_real("time.duration", NAN);
  const double interval = run.config_real("output.discharge_interval", 0);
  double last = d.time.empty() ? 0 : d.time.back();
  if (!run.frames().empty()) last = std::max(last, run.frames().back().time);
  return last < duration - interval - 1e-9 ? last : NAN;
}

}  // namespace

AnalysisResult analyze_run(const std::string& run_path, const AnalysisSettings& settings) {
  validate(settings);
  if (settings.threads > 0) omp_set_num_threads(settings.threads);
  RunFile run(run_path);
  HopperGeometry hopper;
  try {
    hopper = HopperGeometry::from_config(run.config());
  } catch (const std::invalid_argument& e) {
    throw FileError(run_path + ": " + e.what());
  }
  const double ws = std::isfinite(settings.window_start) ? settings.window_start : run.config_real("output.window_start");
  double we = std::isfinite(settings.window_end) ? settings.window_end : run.config_real("output.window_end");
  if (!(we > ws)) throw std::invalid_argument("window [" + text(ws) + ", " + text(we) + "]: the end must be after the start");
  const double stopped_at = run_stopped_at(run);
  const bool stopped_in_window = std::isfinite(stopped_at) && stopped_at < we;
  if (stopped_in_window) we = stopped_at;
  const EulerianSeries series = eulerian_series(run, hopper, ws, we, settings);
  if (stopped_in_window) {
    // A kill between the discharge record of a time and its frame (or in-situ sample) leaves the
    // discharge a sample ahead: the window ends at the last sample the file holds.
    we = std::min(we, series.time.back());
    log_warning(run_path + ": the run stopped at t = " + text(stopped_at) + ", before its time.duration = " +
                run.config_text("time.duration") + " (killed, or still running): the window is cut to [" + text(ws) +
                ", " + text(we) + "]");
  }

  AnalysisResult out;
  out.run_path = run_path;
  out.run_config = run.config();
  out.settings = settings_record(settings, ws, we);
  out.settings["source"] = has_eulerian_record(run) && settings.source != "frames" ? "eulerian" : "frames";

  const std::size_t n_t = series.n_t(), n_p = series.n_planes(), n_pts = series.n_points();
  out.put("/time", series.time, {n_t}, "time", "frame times of the observation window");
  out.put("/surface_height", series.surface, {n_t}, "D", "free-surface height near the axis (highest grain in contact within the MLS radius)");
  out.put("/grid/halfplane/r", series.grid.r, {n_pts}, "D", "radius of each half-plane point");
  out.put("/grid/halfplane/z", series.grid.z, {n_pts}, "D", "height of each half-plane point");
  std::vector<double> ir(series.grid.ir.begin(), series.grid.ir.end()), iz(series.grid.iz.begin(), series.grid.iz.end());
  out.put("/grid/halfplane/ir", std::move(ir), {n_pts}, "1", "integer radial index: r = ir * spacing");
  out.put("/grid/halfplane/iz", std::move(iz), {n_pts}, "1", "integer vertical index: z = (iz + 1/2) * spacing");
  out.put("/grid/halfplane/theta", series.grid.theta, {n_p}, "rad", "azimuth of each half-plane");
  out.put("/grid/axis/z", series.axis_z, {series.n_z()}, "D", "heights of the axis points");
  out.summary["grid_spacing"] = series.grid.spacing;
  out.summary["grid_points"] = static_cast<double>(n_pts);
  out.summary["axis_points"] = static_cast<double>(series.n_z());
  out.summary["frames"] = static_cast<double>(n_t);
  out.summary["window_start"] = ws;
  out.summary["window_end"] = we;
  out.summary["run_stopped_at"] = stopped_at;
  out.summary["hopper_outlet_diameter"] = hopper.outlet_diameter;
  out.summary["hopper_angle"] = hopper.angle_deg;
  out.summary["hopper_height"] = hopper.height;

  for (int q = 0; q < kPlaneQuantities; ++q)
    out.put(std::string("/halfplane/series/") + kPlaneNames[q], series.plane[q], {n_t, n_p, n_pts}, kPlaneUnits[q],
            std::string(kPlaneNames[q]) + " at every half-plane point [time][half-plane][point] (NaN: too few grains)", true);

  measure_mean_fields(series, hopper, settings, out);
  const ProbeContext probe = measure_periodicity(series, settings, out);
  measure_stacking(series, hopper, settings, probe, out);
  measure_propagation(series, settings, probe, out);
  measure_discharge(run, settings, out);
  return out;
}

}  // namespace hf::analysis
