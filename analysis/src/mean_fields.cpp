#include <cmath>
#include <limits>

#include "core/log.hpp"
#include "measurements.hpp"
#include "time_series.hpp"

namespace hf::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* kAxisUnits[kAxisQuantities] = {"D/time", "D/time", "1", "1"};

double finite_mean(const std::vector<double>& v) {
  double sum = 0;
  std::size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      sum += x;
      ++n;
    }
  return n ? sum / n : kNaN;
}
}  // namespace

void measure_mean_fields(const EulerianSeries& s, const HopperGeometry& hopper, const AnalysisSettings& settings,
                         AnalysisResult& out) {
  const std::size_t n_t = s.n_t(), n_z = s.n_z(), n_p = s.n_planes(), n_pts = s.n_points();
  // Half-plane maps: the time mean and std of each half-plane, then their average over the half-planes.
  for (int q = 0; q < kPlaneQuantities; ++q) {
    std::vector<double> mean(n_pts, kNaN), std_(n_pts, kNaN);
#pragma omp parallel for schedule(static)
    for (long il = 0; il < static_cast<long>(n_pts); ++il) {
      const auto i = static_cast<std::size_t>(il);
      double sm = 0, ss = 0;
      int used = 0;
      for (std::size_t p = 0; p < n_p; ++p) {
        const MeanStd m = mean_std({s.plane[q].data() + p * n_pts + i, n_t, n_p * n_pts});
        if (m.count == 0) continue;
        sm += m.mean;
        ss += m.std;
        ++used;
      }
      if (used) {
        mean[i] = sm / used;
        std_[i] = ss / used;
      }
    }
    const std::string name = kPlaneNames[q];
    out.put("/halfplane/mean/" + name, std::move(mean), {n_pts}, kPlaneUnits[q],
            "time mean of " + name + " in the window, averaged over the half-planes");
    out.put("/halfplane/std/" + name, std::move(std_), {n_pts}, kPlaneUnits[q],
            "time standard deviation of " + name + " in the window, averaged over the half-planes");
  }

  // Axis: profiles and space-time diagrams.
  for (int q = 0; q < kAxisQuantities; ++q) {
    std::vector<double> mean(n_z), std_(n_z), cov(n_z), norm(n_t * n_z, kNaN);
#pragma omp parallel for schedule(static)
    for (long kl = 0; kl < static_cast<long>(n_z); ++kl) {
      const auto k = static_cast<std::size_t>(kl);
      const SignalView sig{s.axis[q].data() + k, n_t, n_z};
      const MeanStd m = mean_std(sig);
      mean[k] = m.mean;
      std_[k] = m.std;
      cov[k] = m.mean != 0 ? m.std / std::abs(m.mean) : kNaN;
      const std::vector<double> nq = normalised(sig);
      for (std::size_t t = 0; t < n_t; ++t) norm[t * n_z + k] = nq[t];
    }
    const std::string name = kAxisNames[q];
    out.put("/axis/mean/" + name, std::move(mean), {n_z}, kAxisUnits[q], "time mean of " + name + " along the axis");
    out.put("/axis/std/" + name, std::move(std_), {n_z}, kAxisUnits[q],
            "time standard deviation of " + name + " along the axis");
    out.put("/axis/cov/" + name, std::move(cov), {n_z}, "1", "coefficient of variation std/|mean| of " + name + " along the axis");
    out.put("/axis/series/" + name, s.axis[q], {n_t, n_z}, kAxisUnits[q],
            "space-time diagram Q(t, z) of " + name + " on the axis (NaN: too few grains)", true);
    if (q != kAxisVz)
      out.put("/axis/normalised/" + name, std::move(norm), {n_t, n_z}, "1",
              "normalised space-time diagram (Q - mean_t Q) / std_t Q of " + name + " per height", true);
  }

  // The body of the hopper: away from the wall, the outlet and the lowest free surface of the window.
  double surface_min = hopper.height;
  for (double h : s.surface)
    if (std::isfinite(h)) surface_min = std::min(surface_min, h);
  const double m = settings.body_margin;
  std::vector<double> body(n_pts, 0.0);
  std::vector<double> coord_body, sf_body;
  const auto& cmean = out.get("/halfplane/mean/coordination");
  const auto& smean = out.get("/halfplane/mean/solid_fraction");
  for (std::size_t i = 0; i < n_pts; ++i) {
    const double r = s.grid.r[i], z = s.grid.z[i];
    if (z >= m && z <= surface_min - m && distance_to_wall(hopper, r, z) >= m) {
      body[i] = 1;
      coord_body.push_back(cmean[i]);
      sf_body.push_back(smean[i]);
    }
  }
  if (coord_body.empty()) log_warning("analysis: no half-plane point lies in the hopper body (margin " + std::to_string(m) + " D)");
  out.put("/halfplane/body_mask", std::move(body), {n_pts}, "1",
          "1 where the point is at least body_margin from wall, outlet and lowest free surface");
  out.summary["coordination_body_mean"] = finite_mean(coord_body);
  out.summary["solid_fraction_body_mean"] = finite_mean(sf_body);
  out.summary["surface_min"] = surface_min;
}

}  // namespace hf::analysis
