#include "eulerian_pass.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace hf::analysis {

void EulerianSeries::start(const EulerianPoints& points, std::size_t samples) {
  grid = points.grid;
  axis_z = points.axis_z;
  time.assign(samples, 0.0);
  surface.assign(samples, 0.0);
  for (auto& a : axis) a.assign(samples * n_z(), 0.0);
  for (auto& a : plane) a.assign(samples * n_planes() * n_points(), 0.0);
}

void EulerianSeries::store(std::size_t t, const FrameFields& f) {
  time[t] = f.time;
  surface[t] = f.surface;
  for (int q = 0; q < kAxisQuantities; ++q) std::copy(f.axis[q].begin(), f.axis[q].end(), axis[q].begin() + t * n_z());
  const std::size_t per = n_planes() * n_points();
  for (int q = 0; q < kPlaneQuantities; ++q) std::copy(f.plane[q].begin(), f.plane[q].end(), plane[q].begin() + t * per);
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
  const std::size_t n_t = frames.size();
  if (n_t == 0) {
    s.grid = make_half_plane_grid(hopper, settings.half_planes, settings.grid_spacing, settings.grid_points);
    return s;
  }
  // Two samplers, double-buffered: while the team samples frame t, one thread reads frame t + 1 and
  // builds its neighbour structures, then joins the sampling (dynamic schedule), so no thread idles
  // through the serial HDF5 read.
  EulerianSampler samplers[2] = {EulerianSampler(settings.sampler), EulerianSampler(settings.sampler)};
  FrameFields fields[2];
  Frame frame = run.read_frame(frames.front());
  const EulerianPoints points(hopper, settings, axis_top(frame, hopper, settings));
  s.start(points, n_t);
  load_frame(samplers[0], frame, points, settings, fields[0]);
  std::string read_error;
  for (std::size_t t = 0; t < n_t; ++t) {
    const int b = static_cast<int>(t % 2);
#pragma omp parallel
    {
#pragma omp single nowait
      if (t + 1 < n_t) {
        try {
          load_frame(samplers[1 - b], run.read_frame(frames[t + 1]), points, settings, fields[1 - b]);
        } catch (const std::exception& e) {
          read_error = e.what();
        }
      }
      sample_points(samplers[b], points, fields[b]);
    }
    if (!read_error.empty()) throw FileError(read_error);
    sample_axis_solid_fraction(samplers[b], points, settings.axis_spacing, fields[b]);
    s.store(t, fields[b]);
    if (settings.progress) settings.progress(t + 1, n_t);
  }
  return s;
}

}  // namespace hf::analysis
