#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/log.hpp"
#include "measurements.hpp"
#include "stacking.hpp"

namespace hf::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double waveform_std(const std::vector<double>& w) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (double v : w)
    if (std::isfinite(v)) {
      sum += v;
      sum2 += v * v;
      ++n;
    }
  if (n == 0) return kNaN;
  const double m = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - m * m));
}

// What was stacked against what was asked, in words for summary.json and the warning.
std::string stack_note(double period, double window, int stacked, int asked) {
  if (!std::isfinite(period)) return "no period at the probe: nothing stacked";
  char b[256];
  if (stacked < asked)
    std::snprintf(b, sizeof b, "the window of %.4g time units holds %.3g periods of T = %.4g: stacked %d of the %d asked",
                  window, window / period, period, stacked, asked);
  else
    std::snprintf(b, sizeof b, "stacked %d periods of T = %.4g, as asked (the window of %.4g time units holds %.3g)", stacked,
                  period, window, window / period);
  return b;
}
}  // namespace

void measure_stacking(const EulerianSeries& s, const HopperGeometry& hopper, const AnalysisSettings& settings,
                      const ProbeContext& probe, AnalysisResult& out) {
  const std::size_t n_t = s.n_t(), n_z = s.n_z(), n_p = s.n_planes(), n_pts = s.n_points();
  const int bins = probe.stack_bins;
  const double T = probe.stack_period;
  const StackSettings st{probe.dt, T, settings.stack_periods, bins};
  if (!std::isfinite(T)) log_warning("analysis: no period found at the probe; stacked fields are NaN");
  out.summary["stack_period"] = T;
  out.summary["stack_periods"] = probe.stack_periods;
  out.summary["stack_periods_requested"] = settings.stack_periods;
  out.summary["periods_in_window"] = probe.window_length / T;
  out.summary["stack_bins"] = bins;
  const std::string note = stack_note(T, probe.window_length, probe.stack_periods, settings.stack_periods);
  out.summary_text["stack_periods_note"] = note;
  // A long period leaves fewer periods in the window than asked: they are stacked all the same (a
  // waveform from 2 periods is noisier, not wrong), and the user is told.
  if (std::isfinite(T) && probe.stack_periods < settings.stack_periods) log_warning("analysis: " + note);

  std::vector<double> phase(bins);
  for (int j = 0; j < bins; ++j) phase[j] = std::isfinite(T) ? j * T / bins : kNaN;
  out.put("/stacking/phase", phase, {static_cast<hsize_t>(bins)}, "time", "time within the cycle of each stacked bin");

  // At the probe on the axis (all half-planes meet there: the stack is over periods only).
  const char* axis_names[kAxisQuantities] = {"speed", "vertical_velocity", "coordination", "solid_fraction"};
  std::vector<double> probe_wave[kAxisQuantities];
  for (int q = 0; q < kAxisQuantities; ++q) {
    probe_wave[q] = stack({{s.axis[q].data() + probe.probe_index, n_t, n_z}}, st);
    out.put(std::string("/stacking/probe_axis/") + axis_names[q], probe_wave[q], {static_cast<hsize_t>(bins)}, "",
            std::string("stacked waveform of ") + axis_names[q] + " at the probe on the axis");
    out.datasets[std::string("/stacking/probe_axis/") + axis_names[q]].units =
        (q == kAxisSpeed || q == kAxisVz) ? "D/time" : "1";
  }
  // Positive when velocity lags coordination (the first harmonic of speed peaks later in the cycle).
  const double lag = phase_lag_fraction(probe_wave[kAxisCoordination], probe_wave[kAxisSpeed]);
  out.summary["lag_velocity_coordination"] = lag;
  out.summary_text["lag_velocity_coordination_text"] = lag_text(lag, "velocity", "coordination");
  out.summary["arrival_max_velocity_probe"] = arrival_of_maximum(probe_wave[kAxisSpeed], T);
  out.summary["arrival_max_coordination_probe"] = arrival_of_maximum(probe_wave[kAxisCoordination], T);

  // The off-axis stacking point: its 8 half-plane signals and their stack.
  const double probe_r = std::isfinite(settings.probe_r) ? settings.probe_r : 0.5 * hopper.wall_radius(probe.probe_z);
  std::size_t ip = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n_pts; ++i) {
    const double d = std::hypot(s.grid.r[i] - probe_r, s.grid.z[i] - probe.probe_z);
    if (d < best) {
      best = d;
      ip = i;
    }
  }
  out.summary["stack_point_r"] = n_pts ? s.grid.r[ip] : kNaN;
  out.summary["stack_point_z"] = n_pts ? s.grid.z[ip] : kNaN;
  out.summary["stack_point_index"] = static_cast<double>(ip);
  const char* plane_names[kPlaneQuantities] = {"vertical_velocity", "radial_velocity", "speed", "coordination", "solid_fraction"};
  const char* plane_units[kPlaneQuantities] = {"D/time", "D/time", "D/time", "1", "1"};
  if (n_pts > 0) {
    for (int q : {kPlaneSpeed, kPlaneCoordination}) {
      std::vector<double> sig(n_t * n_p);
      std::vector<SignalView> views;
      for (std::size_t p = 0; p < n_p; ++p) {
        for (std::size_t t = 0; t < n_t; ++t) sig[t * n_p + p] = s.plane[q][(t * n_p + p) * n_pts + ip];
        views.push_back({s.plane[q].data() + p * n_pts + ip, n_t, n_p * n_pts});
      }
      out.put(std::string("/stacking/probe_point/signals_") + plane_names[q], std::move(sig), {n_t, n_p}, plane_units[q],
              std::string("raw ") + plane_names[q] + " at the stacking point in each half-plane [time][half-plane]");
      out.put(std::string("/stacking/probe_point/") + plane_names[q], stack(views, st), {static_cast<hsize_t>(bins)},
              plane_units[q], std::string("stacked waveform of ") + plane_names[q] + " over the half-planes and periods");
    }
  }

  // Stacked fields over one cycle at every half-plane point.
  std::vector<double> coherence(n_pts, kNaN);
  const auto& std_speed = out.get("/halfplane/std/speed");
  for (int q = 0; q < kPlaneQuantities; ++q) {
    std::vector<double> cycle(static_cast<std::size_t>(bins) * n_pts, kNaN);
#pragma omp parallel for schedule(dynamic, 4)
    for (long il = 0; il < static_cast<long>(n_pts); ++il) {
      const auto i = static_cast<std::size_t>(il);
      std::vector<SignalView> views;
      for (std::size_t p = 0; p < n_p; ++p) views.push_back({s.plane[q].data() + p * n_pts + i, n_t, n_p * n_pts});
      const std::vector<double> w = stack(views, st);
      for (int j = 0; j < bins; ++j) cycle[j * n_pts + i] = w[j];
      if (q == kPlaneSpeed && std_speed[i] > 0) coherence[i] = waveform_std(w) / std_speed[i];
    }
    out.put(std::string("/stacking/cycle/") + plane_names[q], std::move(cycle), {static_cast<hsize_t>(bins), n_pts},
            plane_units[q], std::string("stacked ") + plane_names[q] + " over one cycle at every half-plane point [bin][point]");
  }
  out.put("/stacking/coherence", std::move(coherence), {n_pts}, "1",
          "std of the stacked speed waveform over the time std of speed: 1 for a perfectly periodic signal, "
          "about 1/sqrt(planes * periods) for noise");
}

}  // namespace hf::analysis
