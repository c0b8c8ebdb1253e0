#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "measurements.hpp"
#include "period_detection.hpp"
#include "stacking.hpp"
#include "time_series.hpp"

namespace hf::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median_interval(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  if (d.empty()) return kNaN;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
}  // namespace

// Half the window by default, so that every lag averages P = n - L >= L + 1 pairs and no period is
// ruled out in advance that the window could show twice; --max-lag only narrows it. A value beyond
// half the window is refused rather than clamped: a clamped lag would search less than the option says.
std::size_t longest_lag(double max_lag, const std::vector<double>& times) {
  const std::size_t n_t = times.size(), half = n_t > 0 ? (n_t - 1) / 2 : 0;
  const double dt = median_interval(times), window = n_t > 0 ? times.back() - times.front() : 0;
  std::string range = "[";  // appended, not "[" + ...: GCC 12 warns (-Wrestrict) on that temporary
  range += number(dt) + ", " + number(static_cast<double>(half) * dt) +
           "] time units: from one frame interval to half the observation window (" + number(window) + " time units, " +
           std::to_string(n_t) + " frames)";
  if (half < 1 || !(dt > 0)) throw std::invalid_argument("the window holds too few frames for an autocorrelation: lags " + range);
  if (!std::isfinite(max_lag)) return half;
  const double asked = std::round(max_lag / dt);
  if (!(asked >= 1 && asked <= static_cast<double>(half)))
    throw std::invalid_argument("--max-lag = " + number(max_lag) + ": accepted range " + range);
  return static_cast<std::size_t>(asked);
}

ProbeContext measure_periodicity(const EulerianSeries& s, const AnalysisSettings& settings, AnalysisResult& out) {
  ProbeContext ctx;
  const std::size_t n_t = s.n_t(), n_z = s.n_z();
  ctx.dt = median_interval(s.time);
  if (!(ctx.dt > 0)) throw std::invalid_argument("analysis: the window holds fewer than two distinct frame times");

  // Probe height.
  double surface_mean = 0;
  std::size_t n_surface = 0;
  for (double h : s.surface)
    if (std::isfinite(h)) {
      surface_mean += h;
      ++n_surface;
    }
  surface_mean = n_surface ? surface_mean / n_surface : kNaN;
  out.summary["surface_mean"] = surface_mean;
  double probe_z = settings.probe_z;
  if (std::isfinite(settings.probe_below_surface)) {
    if (!std::isfinite(surface_mean))
      throw std::invalid_argument("--probe-below-surface: no free surface found near the axis");
    probe_z = surface_mean - settings.probe_below_surface;
  }
  const double z_top = s.axis_z.empty() ? 0 : s.axis_z.back();
  if (!(probe_z >= 0 && probe_z <= z_top))
    throw std::invalid_argument("probe height " + std::to_string(probe_z) + " D (--probe-z / --probe-below-surface): accepted range [0, " +
                                std::to_string(z_top) + "] D, the axis from the outlet to the free surface");
  ctx.probe_index = static_cast<std::size_t>(std::lround(probe_z / settings.axis_spacing));
  ctx.probe_index = std::min(ctx.probe_index, n_z - 1);
  ctx.probe_z = s.axis_z[ctx.probe_index];

  ctx.window_length = s.time.back() - s.time.front();
  const std::size_t L = longest_lag(settings.max_lag, s.time);
  const std::size_t n_lag = L + 1;
  std::vector<double> lag(n_lag);
  for (std::size_t l = 0; l < n_lag; ++l) lag[l] = l * ctx.dt;
  out.put("/autocorrelation/lag", lag, {n_lag}, "time", "lag dt of the autocorrelation maps");
  out.summary["max_lag"] = static_cast<double>(L) * ctx.dt;
  out.summary["autocorrelation_pairs"] = static_cast<double>(n_t - L);

  struct Q {
    int index;
    const char* name;     // dataset name
    const char* summary;  // summary key suffix ("velocity" is the speed)
    double* period;
  } quantities[] = {{kAxisSpeed, "speed", "velocity", &ctx.period_velocity},
                    {kAxisCoordination, "coordination", "coordination", &ctx.period_coordination},
                    {kAxisSolidFraction, "solid_fraction", "solid_fraction", &ctx.period_solid_fraction}};
  const double threshold = settings.periodic_threshold;
  HeightRun run_speed{}, run_coordination{};
  for (const Q& q : quantities) {
    auto column = [&](std::size_t k) { return SignalView{s.axis[q.index].data() + k, n_t, n_z}; };
    // The probe first: its period T is where A(T, z) and band(T, z) are read at every height.
    const Autocorrelation probe_a = autocorrelation(column(ctx.probe_index), L);
    std::vector<double> probe_band = bartlett_band(probe_a);
    const PeriodSearch found = find_period(probe_a, probe_band, threshold);
    const double period_lag = found.status == PeriodStatus::periodic ? found.lag : kNaN;
    *q.period = period_lag * ctx.dt;

    std::vector<double> map(n_lag * n_z), period(n_z), peak(n_z), at_period(n_z), at_period_band(n_z);
#pragma omp parallel for schedule(dynamic, 16)
    for (long kl = 0; kl < static_cast<long>(n_z); ++kl) {
      const auto k = static_cast<std::size_t>(kl);
      const Autocorrelation a = autocorrelation(column(k), L);
      const std::vector<double> band = bartlett_band(a);
      const PeriodSearch p = find_period(a, band, threshold);
      for (std::size_t l = 0; l < n_lag; ++l) map[l * n_z + k] = a.value[l];
      period[k] = p.lag * ctx.dt;
      peak[k] = p.value;
      at_period[k] = value_at(a.value, period_lag);
      at_period_band[k] = value_at(band, period_lag);
    }
    const std::string base = std::string("/autocorrelation/") + q.name + "/";
    out.put(base + "map", std::move(map), {n_lag, n_z}, "1", std::string("A(dt, z) of ") + q.name + " on the axis", true);
    out.put(base + "period_profile", std::move(period), {n_z}, "time",
            "lag of the dominant peak of A after the zero-lag decay at each height, periodic or not (NaN: none or edge)");
    out.put(base + "peak_profile", std::move(peak), {n_z}, "1", "value of that peak at each height");
    const HeightRun run = periodic_run(at_period, at_period_band, ctx.probe_index, threshold);
    if (q.index == kAxisSpeed) run_speed = run;
    if (q.index == kAxisCoordination) run_coordination = run;
    out.put(base + "at_period", std::move(at_period), {n_z}, "1",
            "A(T, z): autocorrelation at the probe's period T at each height (NaN: the probe is not periodic)");
    out.put(base + "at_period_band", std::move(at_period_band), {n_z}, "1",
            "band(T, z): Bartlett's 95 % noise band of A at the probe's period T at each height");
    out.put(base + "at_probe", probe_a.value, {n_lag}, "1", "A(dt) at the probe height");
    out.put(base + "band_at_probe", std::move(probe_band), {n_lag}, "1",
            "Bartlett's 95 % noise band of A(dt) at the probe height (NaN at lag 0)");
    const std::string key = q.summary;
    out.summary["period_" + key] = *q.period;
    out.summary_text["period_" + key + "_status"] = status_name(found.status);
    out.summary["peak_lag_" + key] = found.lag * ctx.dt;
    out.summary["max_autocorrelation_" + key] = found.value;
    out.summary["band_" + key] = found.band;
  }

  out.summary["probe_z"] = ctx.probe_z;
  out.summary["onset_z_velocity"] = run_speed.found ? s.axis_z[run_speed.lo] : kNaN;
  out.summary["onset_z_coordination"] = run_coordination.found ? s.axis_z[run_coordination.lo] : kNaN;
  auto probe_stat = [&](const char* path) { return out.get(path)[ctx.probe_index]; };
  out.summary["velocity_mean"] = probe_stat("/axis/mean/speed");
  out.summary["velocity_std"] = probe_stat("/axis/std/speed");
  out.summary["velocity_cov"] = probe_stat("/axis/cov/speed");
  out.summary["coordination_mean"] = probe_stat("/axis/mean/coordination");
  out.summary["coordination_std"] = probe_stat("/axis/std/coordination");
  out.summary["coordination_cov"] = probe_stat("/axis/cov/coordination");
  out.summary["solid_fraction_mean"] = probe_stat("/axis/mean/solid_fraction");
  out.summary["dt"] = ctx.dt;

  ctx.stack_period = std::isfinite(ctx.period_velocity) ? ctx.period_velocity : ctx.period_coordination;
  ctx.stack_bins = settings.stack_bins > 0 ? settings.stack_bins
                                           : (std::isfinite(ctx.stack_period) ? std::max(16, static_cast<int>(std::lround(ctx.stack_period / ctx.dt))) : 16);
  ctx.stack_periods = periods_available(n_t, ctx.dt, ctx.stack_period, settings.stack_periods);
  return ctx;
}

}  // namespace hf::analysis
