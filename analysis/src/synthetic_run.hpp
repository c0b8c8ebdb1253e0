#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hdf5_util.hpp"
#include "hopper_geometry.hpp"
#include "run_file.hpp"

namespace hf::analysis {

// Writes run.h5 files by the contract (DESIGN.md) with grains that follow prescribed fields: the
// analysis tests' and benchmark's stand-in for the simulator.
class SyntheticRunWriter {
 public:
  struct Options {
    bool single_precision = false;      // position/velocity as float32 (the contract allows both)
    bool fixed_length_strings = false;  // /config attributes as fixed-length strings instead of variable
    bool angular_velocity = true;       // write the (zero) angular_velocity dataset
  };
  SyntheticRunWriter(const std::string& path, const std::map<std::string, std::string>& config,
                     const std::vector<double>& diameters, Options options);
  SyntheticRunWriter(const std::string& path, const std::map<std::string, std::string>& config,
                     const std::vector<double>& diameters)
      : SyntheticRunWriter(path, config, diameters, Options{}) {}

  void write_discharge(const DischargeRecord& record);
  // position and velocity hold n * 3 values (x y z per grain).
  void write_frame(double time, const std::vector<std::uint32_t>& id, const std::vector<double>& position,
                   const std::vector<double>& velocity, const std::vector<std::uint16_t>& coordination);
  std::size_t frames_written() const { return frames_; }
  // The open file, for groups this writer does not make itself (an in-situ record, through the
  // run's own SeriesGroup).
  hid_t file() const { return file_; }

 private:
  H5Id file_;
  H5Id frames_group_;
  Options options_;
  std::size_t frames_ = 0;
};

// /config for a synthetic run: the hopper keys, the window and output interval, a version and a seed.
std::map<std::string, std::string> synthetic_config(const HopperGeometry& hopper, double window_start,
                                                    double window_end, double interval);

// Grain centres on a simple cubic lattice of the given spacing, each displaced by a uniform random
// jitter in [-jitter, jitter]^3 (seeded), kept when at least `wall_clearance` inside the cone and
// below z_max.
std::vector<std::array<double, 3>> lattice_in_cone(const HopperGeometry& hopper, double spacing, double jitter,
                                                   unsigned seed, double z_max, double wall_clearance);

// A flow whose speed and coordination oscillate with period T as a wave travelling along z at
// `wave_speed` (positive upward), velocity lagging coordination by `lag` (fraction of T):
//   c(z, t)  = c0 + c1 sin(2 pi ((t - z / wave_speed) / T))
//   |v|(z, t) = v0 + v1 sin(2 pi ((t - z / wave_speed) / T - lag)),  velocity pointing down (-z)
struct PeriodicFlow {
  double period = 0.1;
  double wave_speed = -500;
  double lag = 0.2;
  double speed_mean = 1, speed_amplitude = 0.2;
  double coordination_mean = 5, coordination_amplitude = 1;
  double speed(double z, double t) const;
  double coordination(double z, double t) const;
};

// Integer coordination from a continuous field: floor(c + u) with a fixed per-grain offset u in [0, 1),
// so that the average over many grains follows c (the contract stores coordination as uint16).
std::uint16_t dithered_coordination(double c, std::uint32_t grain_id);

}  // namespace hf::analysis

namespace hf::analysis {

// A whole synthetic run: grains of diameter 1 on a jittered lattice filling the hopper, static, with
// velocity and coordination from `flow`; frames every dt from t0 (the window), discharge record at a
// constant rate `discharge_rate` from t = 0.5 (every 0.01).
struct SyntheticRunSpec {
  HopperGeometry hopper{6, 60, 16};
  double spacing = 1, jitter = 0.15;
  unsigned seed = 7;
  int frames = 520;
  double t0 = 5, dt = 0.002;
  PeriodicFlow flow;
  double discharge_rate = 200;
  SyntheticRunWriter::Options options;
};
// Returns the number of grains written.
std::size_t write_periodic_run(const std::string& path, const SyntheticRunSpec& spec);

}  // namespace hf::analysis
