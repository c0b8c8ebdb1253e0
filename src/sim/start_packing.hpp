#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/config.hpp"
#include "core/particles.hpp"
#include "sim/run_checkpoint.hpp"
#include "sim/run_driver.hpp"
#include "sim/simulation.hpp"
#include "walls/hopper_walls.hpp"

namespace hf {

// The grains the discharge starts from: those of sample.source (a grain CSV or a packing file,
// no fill), or the settled packing of fill.state when its key matches, or a fresh sample
// filled into the hopper and settled (continued from `fill_checkpoint` when given), saved to
// fill.state first so that a reused fill and a fresh one are the same start.
struct StartPacking {
  Particles grains;
  std::map<std::string, std::string> provenance;  // for /config: where the grains came from
  bool interrupted = false;                        // the fill was stopped (its checkpoint is written)
  bool fill_reused = false;
  std::uint64_t fill_steps = 0;
  double fill_time = 0, fill_wall_seconds = 0;
};

struct FillContext {
  const Config& config;
  const Hopper* hopper;                 // null without hopper walls
  SimulationSettings settings;          // the discharge's; the fill adapts its own
  std::string checkpoint_path, config_key;
  const RunCheckpoint* fill_checkpoint;  // continue the fill from here
  const RunRequest& request;            // stop flag and progress
};

StartPacking prepare_start(const FillContext& ctx);

}  // namespace hf
