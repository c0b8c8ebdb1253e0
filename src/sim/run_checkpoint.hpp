#pragma once
#include <cstdint>
#include <string>

#include "core/particles.hpp"
#include "sim/simulation.hpp"

namespace hf {

// A discharge checkpoint: everything Simulation::restore needs to continue bit for bit, taken
// right after Simulation::checkpoint_boundary(): the grains as stored (slot order, force and
// torque included), the tangential springs, the rebuild counter, removed ids and mass, time and
// step. The output schedule is a function of the step alone, so the step is the scheduler's
// whole state. `config_key` ties the checkpoint to the run's config.
// Stored as an hf::Checkpoint (io/checkpoint.hpp), so runs and stages share one file format.
struct RunCheckpoint {
  std::string stage = "discharge";
  std::string config_key;
  std::uint64_t step = 0;
  double initial_mass = 0;
  std::size_t initial_grains = 0;
  Particles grains;
  Simulation::RestoredState state;
};

// Call right after sim.checkpoint_boundary(). The springs are sim.export_history() taken here,
// after the boundary's rebuild: exactly the springs that rebuild carried over, which restore()
// re-imports onto the same rebuild. Atomic (see write_checkpoint). Throws IoError.
void write_run_checkpoint(const std::string& path, const Simulation& sim, const RunCheckpoint& meta);
// Throws IoError naming the file when it is missing, not a checkpoint, or lacks a run field.
RunCheckpoint read_run_checkpoint(const std::string& path);

}  // namespace hf
