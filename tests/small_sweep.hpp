#pragma once
// A sweep small enough for tests that run it: 300 grains filled into a cone (L = 3, 60 degrees,
// H = 9; about 16,400 fill steps), then 2 time units of discharge (20,000 steps, a frame every
// 0.05), swept over output.checkpoint_interval. Checkpoints do not change a run, so every point
// is the same trajectory bit for bit: each point is the uninterrupted reference of the others.
// The first checkpoint of the 0.05 point comes 2.5 % into its discharge, which leaves the tests
// that stop it time to do so before it ends.
#include <filesystem>
#include <fstream>
#include <string>

inline std::filesystem::path write_small_sweep(const std::filesystem::path& dir, const std::string& values = "0.05 0.1 0.2") {
  std::ofstream(dir / "base.ini") << "[sample]\ngrains = 300\ndistribution = uniform\ncov_diameter = 0.3\nseed = 3\n"
                                  << "[hopper]\noutlet_diameter = 3\nangle = 60\nheight = 9\nremoval_depth = 2\n"
                                  << "[contact]\nkn = 1e4\nkt = 1e4\ndamping_ratio = 0.3\n"
                                  << "[time]\ndt = 1e-4\nduration = 2\n"
                                  << "[fill]\ndt = 2e-4\ndamping = 3\nke_threshold = 1e-2\nmax_time = 20\n"
                                  << "[output]\ninterval = 0.05\ncoarse_interval = 0.05\nwindow_start = 0\n"
                                  << "window_end = 2\nprecision = float64\n"
                                  << "[run]\nthreads = 1\n";
  // The probe at z = 4: the default (40 D) is above this hopper.
  std::ofstream(dir / "sweep.ini") << "[sweep]\nbase = base.ini\nkey = output.checkpoint_interval\nvalues = " << values
                                   << "\nanalyze = --probe-z 4\nout = " << (dir / "out").string() << "\n";
  return dir / "sweep.ini";
}

// The folder of the point with this value.
inline std::filesystem::path small_sweep_point(const std::filesystem::path& dir, const std::string& value) {
  return dir / "out" / ("output.checkpoint_interval=" + value);
}
