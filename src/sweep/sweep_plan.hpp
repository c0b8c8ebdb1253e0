#pragma once
#include <string>
#include <vector>

namespace hf {

// One run of a parametric series: the base config with these --set assignments, written to out_dir.
struct SweepPoint {
  std::string value;
  std::vector<std::string> sets;
  std::string out_dir;
};

// A sweep file (configs/sweeps/README.md): one [sweep] section with base, key, values,
// optional set / set.<value>, analyze, out. Paths are resolved relative to the sweep file.
struct SweepPlan {
  std::string base_config;
  std::string key;
  std::string out_root;
  std::vector<std::string> analyze_args;  // sweep.analyze: options for every `hopperflow analyze`
  std::vector<SweepPoint> points;
};

// Throws ConfigError naming the file and the key that is missing or malformed.
SweepPlan read_sweep_plan(const std::string& path);

}  // namespace hf
