#include <cmath>
#include <limits>

#include "measurements.hpp"
#include "period_detection.hpp"
#include "stacking.hpp"
#include "time_series.hpp"

namespace hf::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Arrival times along a line, unwrapped from the reference index outwards (neighbours differ by less
// than T/2 when the line is sampled finely enough).
std::vector<double> unwrap_from(const std::vector<double>& t, std::size_t ref, double period) {
  std::vector<double> u(t.size(), kNaN);
  if (ref >= t.size() || !std::isfinite(t[ref])) return u;
  u[ref] = t[ref];
  for (std::size_t k = ref + 1; k < t.size() && std::isfinite(t[k]) && std::isfinite(u[k - 1]); ++k)
    u[k] = u[k - 1] + wrap_centered(t[k] - u[k - 1], period);
  for (std::size_t k = ref; k-- > 0 && std::isfinite(t[k]) && std::isfinite(u[k + 1]);)
    u[k] = u[k + 1] + wrap_centered(t[k] - u[k + 1], period);
  return u;
}

// Speed (signed: positive along increasing coordinate) from the slope of unwrapped arrival times over [lo, hi].
double line_speed(const std::vector<double>& x, const std::vector<double>& arrival, std::size_t lo, std::size_t hi) {
  std::vector<double> xs, ts;
  for (std::size_t k = lo; k <= hi && k < x.size(); ++k) {
    xs.push_back(x[k]);
    ts.push_back(arrival[k]);
  }
  const LinearFit f = linear_fit(xs, ts);
  return f.count >= 3 && f.slope != 0 ? 1.0 / f.slope : kNaN;
}

struct LineResult {
  std::vector<double> stacked, arrival_max, arrival_min;
};

LineResult stack_line(const std::vector<SignalView>& columns, const StackSettings& st, std::size_t ref) {
  const std::size_t n = columns.size();
  LineResult r;
  r.stacked.assign(static_cast<std::size_t>(st.bins) * n, kNaN);
  std::vector<double> tmax(n, kNaN), tmin(n, kNaN);
#pragma omp parallel for schedule(dynamic, 16)
  for (long kl = 0; kl < static_cast<long>(n); ++kl) {
    const auto k = static_cast<std::size_t>(kl);
    const std::vector<double> w = stack({columns[k]}, st);
    for (int j = 0; j < st.bins; ++j) r.stacked[j * n + k] = w[j];
    tmax[k] = arrival_of_maximum(w, st.period);
    tmin[k] = arrival_of_minimum(w, st.period);
  }
  r.arrival_max = unwrap_from(tmax, ref, st.period);
  r.arrival_min = unwrap_from(tmin, ref, st.period);
  return r;
}
}  // namespace

void measure_propagation(const EulerianSeries& s, const AnalysisSettings& settings, const ProbeContext& probe,
                         AnalysisResult& out) {
  const std::size_t n_t = s.n_t(), n_z = s.n_z(), n_p = s.n_planes(), n_pts = s.n_points();
  const double T = probe.stack_period;
  const int bins = probe.stack_bins;
  const StackSettings st{probe.dt, T, settings.stack_periods, bins};
  const double thr = settings.periodic_threshold;

  // Arrival-time maps on the half-plane and their gradients (wrapped differences between neighbours).
  const auto& cycle = out.get("/stacking/cycle/speed");
  const auto& coherence = out.get("/stacking/coherence");
  std::vector<double> tmax(n_pts, kNaN), tmin(n_pts, kNaN);
  for (std::size_t i = 0; i < n_pts; ++i) {
    std::vector<double> w(bins);
    for (int j = 0; j < bins; ++j) w[j] = cycle[j * n_pts + i];
    tmax[i] = arrival_of_maximum(w, T);
    tmin[i] = arrival_of_minimum(w, T);
  }
  const HalfPlaneGrid& g = s.grid;
  std::vector<int> lookup(static_cast<std::size_t>(g.n_r) * g.n_z, -1);
  for (std::size_t i = 0; i < n_pts; ++i) lookup[static_cast<std::size_t>(g.iz[i]) * g.n_r + g.ir[i]] = static_cast<int>(i);
  auto at = [&](int ir, int iz) { return (ir < 0 || iz < 0 || ir >= g.n_r || iz >= g.n_z) ? -1 : lookup[static_cast<std::size_t>(iz) * g.n_r + ir]; };
  auto derivative = [&](const std::vector<double>& t, std::size_t i, int dr, int dz) {
    const int a = at(g.ir[i] - dr, g.iz[i] - dz), b = at(g.ir[i] + dr, g.iz[i] + dz);
    const bool fa = a >= 0 && std::isfinite(t[a]), fb = b >= 0 && std::isfinite(t[b]);
    if (!std::isfinite(t[i])) return kNaN;
    if (fa && fb) return wrap_centered(t[b] - t[a], T) / (2 * g.spacing);
    if (fb) return wrap_centered(t[b] - t[i], T) / g.spacing;
    if (fa) return wrap_centered(t[i] - t[a], T) / g.spacing;
    return kNaN;
  };
  for (const char* which : {"max", "min"}) {
    const std::vector<double>& t = which[1] == 'a' ? tmax : tmin;
    std::vector<double> gr(n_pts), gz(n_pts), cr(n_pts, kNaN), cz(n_pts, kNaN);
    double sgr = 0, sgz = 0;
    int used = 0;
    for (std::size_t i = 0; i < n_pts; ++i) {
      gr[i] = derivative(t, i, 1, 0);
      gz[i] = derivative(t, i, 0, 1);
      const double g2 = gr[i] * gr[i] + gz[i] * gz[i];
      if (g2 > 0) {
        cr[i] = gr[i] / g2;  // the wave moves towards later arrival, at speed 1/|grad t|
        cz[i] = gz[i] / g2;
      }
      if (coherence[i] >= thr && std::isfinite(g2)) {
        sgr += gr[i];
        sgz += gz[i];
        ++used;
      }
    }
    const std::string base = std::string("/propagation/arrival_") + which;
    out.put(base, t, {n_pts}, "time", std::string("time within the cycle of the stacked speed ") + which + "imum at each half-plane point");
    out.put(base + "_gradient_r", std::move(gr), {n_pts}, "time/D", "radial derivative of the arrival time (wrapped differences)");
    out.put(base + "_gradient_z", std::move(gz), {n_pts}, "time/D", "vertical derivative of the arrival time");
    out.put(base + "_velocity_r", std::move(cr), {n_pts}, "D/time", "radial component of the local propagation velocity grad t / |grad t|^2");
    out.put(base + "_velocity_z", std::move(cz), {n_pts}, "D/time", "vertical component of the local propagation velocity");
    const double mr = used ? sgr / used : kNaN, mz = used ? sgz / used : kNaN, mg = std::hypot(mr, mz);
    const std::string key = std::string("wave_") + which + "_halfplane_";
    out.summary[key + "speed"] = mg > 0 ? 1.0 / mg : kNaN;
    out.summary[key + "direction_r"] = mg > 0 ? mr / mg : kNaN;
    out.summary[key + "direction_z"] = mg > 0 ? mz / mg : kNaN;
    out.summary[key + "points"] = used;
  }

  // Vertical line: the axis at full resolution; fitted over the periodic run of heights around the probe.
  std::vector<SignalView> cols;
  for (std::size_t k = 0; k < n_z; ++k) cols.push_back({s.axis[kAxisSpeed].data() + k, n_t, n_z});
  const LineResult v = stack_line(cols, st, probe.probe_index);
  const HeightRun run = periodic_run(out.get("/autocorrelation/speed/at_period"),
                                     out.get("/autocorrelation/speed/at_period_band"), probe.probe_index, thr);
  const std::size_t lo = run.lo, hi = run.hi;
  out.put("/propagation/vertical/z", s.axis_z, {n_z}, "D", "heights of the vertical line (the axis)");
  out.put("/propagation/vertical/stacked_speed", v.stacked, {static_cast<hsize_t>(bins), n_z}, "D/time",
          "stacked speed along the axis [bin][z]");
  out.put("/propagation/vertical/arrival_max", v.arrival_max, {n_z}, "time", "arrival time of the speed maximum, unwrapped from the probe");
  out.put("/propagation/vertical/arrival_min", v.arrival_min, {n_z}, "time", "arrival time of the speed minimum, unwrapped from the probe");
  const double c_max = line_speed(s.axis_z, v.arrival_max, lo, hi), c_min = line_speed(s.axis_z, v.arrival_min, lo, hi);
  out.summary["wave_speed_axis_max"] = c_max;
  out.summary["wave_speed_axis_min"] = c_min;
  out.summary["wave_fit_z_low"] = s.axis_z.empty() ? kNaN : s.axis_z[lo];
  out.summary["wave_fit_z_high"] = s.axis_z.empty() ? kNaN : s.axis_z[hi];
  out.summary_text["wave_direction_axis"] = std::isfinite(c_max) ? (c_max > 0 ? "up" : "down") : "none";

  // Radial line: the half-plane row at the stacking point's height, averaged over the half-planes.
  if (n_pts > 0) {
    const auto ip = static_cast<std::size_t>(out.scalar("stack_point_index"));
    std::vector<std::size_t> row;
    for (std::size_t i = 0; i < n_pts; ++i)
      if (g.iz[i] == g.iz[ip]) row.push_back(i);
    std::vector<double> r, stacked(static_cast<std::size_t>(bins) * row.size()), rmax(row.size()), rmin(row.size());
    for (std::size_t k = 0; k < row.size(); ++k) {
      r.push_back(g.r[row[k]]);
      for (int j = 0; j < bins; ++j) stacked[j * row.size() + k] = cycle[j * n_pts + row[k]];
      rmax[k] = tmax[row[k]];
      rmin[k] = tmin[row[k]];
    }
    std::size_t ref = 0;
    for (std::size_t k = 0; k < row.size(); ++k)
      if (row[k] == ip) ref = k;
    rmax = unwrap_from(rmax, ref, T);
    rmin = unwrap_from(rmin, ref, T);
    out.put("/propagation/radial/r", r, {row.size()}, "D", "radii of the radial line");
    out.put("/propagation/radial/stacked_speed", std::move(stacked), {static_cast<hsize_t>(bins), row.size()}, "D/time",
            "stacked speed along the radial line (half-planes and periods) [bin][r]");
    out.put("/propagation/radial/arrival_max", rmax, {row.size()}, "time", "arrival time of the speed maximum along r, unwrapped");
    out.put("/propagation/radial/arrival_min", rmin, {row.size()}, "time", "arrival time of the speed minimum along r, unwrapped");
    out.summary["radial_line_z"] = g.z[ip];
    out.summary["wave_speed_radial_max"] = line_speed(r, rmax, 0, row.size() - 1);
  }
  (void)n_p;
}

}  // namespace hf::analysis
