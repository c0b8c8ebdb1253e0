#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "measurements.hpp"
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

// The lowest height of the contiguous run of heights around the probe where A(T, z) >= threshold.
double onset_height(const std::vector<double>& a_at_period, const std::vector<double>& z, std::size_t probe,
                    double threshold) {
  if (!(a_at_period[probe] >= threshold)) return kNaN;
  std::size_t k = probe;
  while (k > 0 && a_at_period[k - 1] >= threshold) --k;
  return z[k];
}
}  // namespace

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

  const long max_lag = std::min<long>(std::lround(settings.max_lag / ctx.dt), static_cast<long>(n_t) - 2);
  if (max_lag < 2) throw std::invalid_argument("--max-lag " + std::to_string(settings.max_lag) + ": must span at least 2 frames (dt = " + std::to_string(ctx.dt) + ") and the window must hold more frames");
  const std::size_t n_lag = static_cast<std::size_t>(max_lag) + 1;
  std::vector<double> lag(n_lag);
  for (std::size_t l = 0; l < n_lag; ++l) lag[l] = l * ctx.dt;
  out.put("/autocorrelation/lag", lag, {n_lag}, "time", "lag dt of the autocorrelation maps");

  struct Q {
    int index;
    const char* name;
    double* period;
  } quantities[] = {{kAxisSpeed, "speed", &ctx.period_velocity},
                    {kAxisCoordination, "coordination", &ctx.period_coordination},
                    {kAxisSolidFraction, "solid_fraction", &ctx.period_solid_fraction}};
  std::vector<double> at_period_speed, at_period_coordination;
  for (const Q& q : quantities) {
    std::vector<double> map(n_lag * n_z), period(n_z), peak(n_z);
#pragma omp parallel for schedule(dynamic, 16)
    for (long kl = 0; kl < static_cast<long>(n_z); ++kl) {
      const auto k = static_cast<std::size_t>(kl);
      const std::vector<double> a = autocorrelation({s.axis[q.index].data() + k, n_t, n_z}, n_lag - 1);
      for (std::size_t l = 0; l < n_lag; ++l) map[l * n_z + k] = a[l];
      const Peak p = dominant_peak(a);
      period[k] = p.lag * ctx.dt;
      peak[k] = p.value;
    }
    std::vector<double> at_probe(n_lag);
    for (std::size_t l = 0; l < n_lag; ++l) at_probe[l] = map[l * n_z + ctx.probe_index];
    const Peak probe_peak = dominant_peak(at_probe);
    *q.period = probe_peak.lag * ctx.dt;
    std::vector<double> at_period(n_z, kNaN);
    if (std::isfinite(*q.period))
      for (std::size_t k = 0; k < n_z; ++k) {
        std::vector<double> col(n_lag);
        for (std::size_t l = 0; l < n_lag; ++l) col[l] = map[l * n_z + k];
        at_period[k] = value_at(col, *q.period / ctx.dt);
      }
    const std::string base = std::string("/autocorrelation/") + q.name + "/";
    out.put(base + "map", std::move(map), {n_lag, n_z}, "1", std::string("A(dt, z) of ") + q.name + " on the axis", true);
    out.put(base + "period_profile", std::move(period), {n_z}, "time",
            "lag of the dominant non-zero-lag peak of A at each height (NaN: none)");
    out.put(base + "peak_profile", std::move(peak), {n_z}, "1", "value of that peak at each height");
    out.put(base + "at_period", at_period, {n_z}, "time",
            "A(T, z): autocorrelation at the probe's period T at each height");
    out.datasets[base + "at_period"].units = "1";
    out.put(base + "at_probe", std::move(at_probe), {n_lag}, "1", "A(dt) at the probe height");
    out.summary[std::string("period_") + (q.index == kAxisSpeed ? "velocity" : q.name)] = *q.period;
    out.summary[std::string("max_autocorrelation_") + (q.index == kAxisSpeed ? "velocity" : q.name)] = probe_peak.value;
    if (q.index == kAxisSpeed) at_period_speed = std::move(at_period);
    if (q.index == kAxisCoordination) at_period_coordination = std::move(at_period);
  }

  out.summary["probe_z"] = ctx.probe_z;
  out.summary["onset_z_velocity"] = onset_height(at_period_speed, s.axis_z, ctx.probe_index, settings.periodic_threshold);
  out.summary["onset_z_coordination"] =
      onset_height(at_period_coordination, s.axis_z, ctx.probe_index, settings.periodic_threshold);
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
