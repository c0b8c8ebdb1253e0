#pragma once
#include <vector>

#include "analysis_settings.hpp"
#include "eulerian_points.hpp"
#include "run_file.hpp"
#include "sampling_grid.hpp"

namespace hf::analysis {

// The fields at the fixed points for every sample of the window (NaN where MLS is missing), from
// the run's frames (run_eulerian_pass) or from its in-situ record (eulerian_record.hpp); both hold
// the single-precision values of FrameFields.
struct EulerianSeries {
  std::vector<double> time;            // [n_t]
  std::vector<double> surface;         // [n_t] free-surface height near the axis (NaN: no grain there)
  std::vector<double> axis_z;          // [n_z]
  HalfPlaneGrid grid;
  // axis[q][t * n_z + k]; plane[q][(t * n_planes + p) * n_points + i]
  std::vector<double> axis[kAxisQuantities];
  std::vector<double> plane[kPlaneQuantities];
  std::size_t n_t() const { return time.size(); }
  std::size_t n_z() const { return axis_z.size(); }
  std::size_t n_planes() const { return grid.theta.size(); }
  std::size_t n_points() const { return grid.size(); }

  void start(const EulerianPoints& points, std::size_t n_t);  // grids and arrays for n_t samples
  void store(std::size_t t, const FrameFields& fields);       // sample t
};

// Frames of the run inside [start, end] (a tolerance of 1e-9 time units on both ends).
std::vector<std::size_t> frames_in_window(const RunFile& run, double start, double end);

// The frame loop: reads each window frame, builds its neighbour structures and samples every point
// (in parallel over points). The axis runs from the outlet to min(H, free surface of the first frame).
EulerianSeries run_eulerian_pass(const RunFile& run, const HopperGeometry& hopper,
                                 const std::vector<std::size_t>& frames, const AnalysisSettings& settings);

}  // namespace hf::analysis
