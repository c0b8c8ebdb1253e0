#pragma once
// A tiny hopper discharge for the tests that run `hopperflow run` end to end: a few hundred
// grains, no fill, a second or so of run time.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <string>

// A loose lattice of grains (diameters 0.8 .. 1.0, deterministic) inside a cone of
// outlet diameter 4, wall 60 degrees, up to z = 7: written as a sample.source CSV.
inline std::size_t write_tiny_hopper_grains(const std::filesystem::path& csv) {
  std::ofstream out(csv);
  out << "x,y,z,vx,vy,vz,wx,wy,wz,diameter\n" << std::setprecision(17);
  const double cot = 1 / std::tan(60 * std::numbers::pi / 180);
  std::size_t n = 0;
  for (int k = 0; k < 7; ++k)
    for (int j = -8; j <= 8; ++j)
      for (int i = -8; i <= 8; ++i) {
        const double x = 1.05 * i, y = 1.05 * j, z = 0.6 + 1.05 * k;
        if (std::hypot(x, y) + 0.6 > 2 + (z - 0.6) * cot) continue;
        const double d = 0.8 + 0.2 * ((i * 7 + j * 13 + k * 5 + 100) % 11) / 10.0;
        out << x << ',' << y << ',' << z << ",0,0,-1,0,0,0," << d << '\n';
        ++n;
      }
  return n;
}

// Its config: frames every 0.01 in the window [0.2, 0.4], every 0.05 elsewhere; `output_extra`
// adds lines to [output] (e.g. "eulerian = on\n").
inline void write_config(const std::filesystem::path& ini, const std::filesystem::path& csv, double duration,
                         double checkpoint_interval = 0.1, const std::string& output_extra = "") {
  std::ofstream out(ini);
  out << "[sample]\nsource = " << csv.string() << "\n"
      << "[world]\nwalls = hopper\n"
      << "[hopper]\noutlet_diameter = 4\nangle = 60\nheight = 8\nremoval_depth = 1\n"
      << "[contact]\nkn = 1e4\nkt = 1e4\ndamping_ratio = 0.3\nfriction = 0.3\nwall_friction = 0.3\n"
      << "[time]\ndt = 1e-4\nduration = " << duration << "\n"
      << "[output]\ninterval = 0.01\ncoarse_interval = 0.05\nwindow_start = 0.2\nwindow_end = 0.4\n"
      << "discharge_interval = 0.01\ncheckpoint_interval = " << checkpoint_interval << "\nprecision = float64\n"
      << output_extra << "[run]\nthreads = 1\n";
}
