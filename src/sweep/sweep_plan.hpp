#pragma once
#include <string>
#include <vector>

#include "core/config.hpp"

namespace hf {

// One run of a parametric series: the base config with these --set assignments, written to out_dir.
struct SweepPoint {
  std::string value;
  std::vector<std::string> sets;      // the sweep file's `set`, then key=value, then its set.<value>
  std::vector<std::string> own_keys;  // keys the point gives itself: the sweep key, output.file, set.<value>'s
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

// Throws ConfigError naming the file and the key that is missing or malformed, or the point
// whose resolved config (resolve_point_config without common assignments) is refused.
SweepPlan read_sweep_plan(const std::string& path);

// The --set assignments of the point's `hopperflow run`, in the order it applies them: the
// point's sets, then the common ones given to the sweep (which win over the sweep file's `set`).
std::vector<std::string> point_assignments(const SweepPoint& point, const std::vector<std::string>& common_sets);

// The config the point's `hopperflow run` resolves: the base file, point_assignments, then
// output.file in out_dir, with every key, range and cross-key check of Config::load. A common
// assignment of one of the point's own_keys is refused: it would silently replace that value at
// every point. Throws ConfigError naming the point, the key, the value and what is accepted.
Config resolve_point_config(const SweepPlan& plan, const SweepPoint& point, const std::vector<std::string>& common_sets);

}  // namespace hf
