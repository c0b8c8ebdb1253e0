#include "eulerian_pass.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hf::analysis {

double free_surface_height(const Frame& frame, double radius) {
  double top = -std::numeric_limits<double>::infinity();
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (frame.coordination[i] >= 1 && frame.x[i] * frame.x[i] + frame.y[i] * frame.y[i] < r2) top = std::max(top, frame.z[i]);
  return std::isfinite(top) ? top : std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::size_t> frames_in_window(const RunFile& run, double start, double end) {
  std::vector<std::size_t> out;
  const auto& frames = run.frames();
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].time >= start - 1e-9 && frames[i].time <= end + 1e-9) out.push_back(i);
  return out;
}

EulerianSeries run_eulerian_pass(const RunFile& run, const HopperGeometry& hopper,
                                 const std::vector<std::size_t>& frames, const AnalysisSettings& settings) {
  EulerianSeries s;
  s.grid = make_half_plane_grid(hopper, settings.half_planes, settings.grid_spacing, settings.grid_points);
  const std::size_t n_t = frames.size();
  if (n_t == 0) return s;

  // Two samplers, double-buffered: while the team samples frame t, one thread reads frame t + 1 and
  // builds its neighbour structures, then joins the sampling (dynamic schedule), so no thread idles
  // through the serial HDF5 read.
  EulerianSampler samplers[2] = {EulerianSampler(settings.sampler), EulerianSampler(settings.sampler)};
  Frame frame = run.read_frame(frames.front());
  double z_top = free_surface_height(frame, settings.sampler.mls.radius);
  if (!std::isfinite(z_top) || z_top > hopper.height) z_top = hopper.height;
  s.axis_z = make_axis_grid(z_top, settings.axis_spacing);

  const std::size_t n_z = s.n_z(), n_p = s.n_planes(), n_pts = s.n_points();
  for (auto& a : s.axis) a.assign(n_t * n_z, 0.0);
  for (auto& a : s.plane) a.assign(n_t * n_p * n_pts, 0.0);
  s.time.resize(n_t);
  s.surface.resize(n_t);
  std::vector<double> cos_t(n_p), sin_t(n_p);
  for (std::size_t p = 0; p < n_p; ++p) {
    cos_t[p] = std::cos(s.grid.theta[p]);
    sin_t[p] = std::sin(s.grid.theta[p]);
  }
  const long n_axis = static_cast<long>(n_z), n_total = n_axis + static_cast<long>(n_p * n_pts);

  s.time[0] = frame.time;
  s.surface[0] = free_surface_height(frame, settings.sampler.mls.radius);
  samplers[0].set_frame(frame);
  std::string read_error;
  for (std::size_t t = 0; t < n_t; ++t) {
    const EulerianSampler& sampler = samplers[t % 2];
#pragma omp parallel
    {
#pragma omp single nowait
      if (t + 1 < n_t) {
        try {
          const Frame next = run.read_frame(frames[t + 1]);
          s.time[t + 1] = next.time;
          s.surface[t + 1] = free_surface_height(next, settings.sampler.mls.radius);
          samplers[(t + 1) % 2].set_frame(next);
        } catch (const std::exception& e) {
          read_error = e.what();
        }
      }
#pragma omp for schedule(dynamic, 8)
      for (long j = 0; j < n_total; ++j) {
        if (j < n_axis) {
          const PointValue v = sampler.on_axis_mls(s.axis_z[j]);
          const std::size_t o = t * n_z + j;
          s.axis[kAxisSpeed][o] = std::sqrt(v.vx * v.vx + v.vy * v.vy + v.vz * v.vz);
          s.axis[kAxisVz][o] = v.vz;
          s.axis[kAxisCoordination][o] = v.coordination;
        } else {
          const std::size_t k = static_cast<std::size_t>(j - n_axis), p = k / n_pts, i = k % n_pts;
          const double r = s.grid.r[i];
          const PointValue v = sampler.at(r * cos_t[p], r * sin_t[p], s.grid.z[i]);
          const std::size_t o = (t * n_p + p) * n_pts + i;
          s.plane[kPlaneVz][o] = v.vz;
          s.plane[kPlaneVr][o] = v.vx * cos_t[p] + v.vy * sin_t[p];
          s.plane[kPlaneSpeed][o] = std::sqrt(v.vx * v.vx + v.vy * v.vy + v.vz * v.vz);
          s.plane[kPlaneCoordination][o] = v.coordination;
          s.plane[kPlaneSolidFraction][o] = v.solid_fraction;
        }
      }
    }
    if (!read_error.empty()) throw FileError(read_error);
    const std::vector<double> phi = sampler.axis_solid_fraction(n_z, settings.axis_spacing);
    std::copy(phi.begin(), phi.end(), s.axis[kAxisSolidFraction].begin() + t * n_z);
    if (settings.progress) settings.progress(t + 1, n_t);
  }
  return s;
}

}  // namespace hf::analysis
