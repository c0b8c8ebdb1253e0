#pragma once
#include <cstdint>
#include <string>

#include "core/particles.hpp"
#include "sim/simulation.hpp"

namespace hf {

// A checkpoint of a stage ("fill" or "discharge") at any step after the first: everything
// Simulation::restore needs to continue bit for bit: the grains as stored (slot order, force
// and torque included), the positions of the last pair-list rebuild, the tangential springs,
// the rebuild counter, removed ids and mass, time and step. The output schedule is a function
// of the step alone, so the step is the scheduler's whole state. `config_key` ties the
// checkpoint to the run's config.
// Stored as an hf::Checkpoint (io/checkpoint.hpp), so runs and stages share one file format.
struct RunCheckpoint {
  std::string stage = "discharge";
  std::string config_key;
  std::uint64_t step = 0;
  double initial_mass = 0;
  std::size_t initial_grains = 0;
  double wall_seconds = 0;  // wall-clock time the stage had taken up to the checkpoint
  Particles grains;
  Simulation::RestoredState state;
};

// At any step after the first (std::logic_error before). Atomic (see write_checkpoint).
// Throws IoError.
void write_run_checkpoint(const std::string& path, const Simulation& sim, const RunCheckpoint& meta);
// Throws IoError naming the file when it is missing, not a checkpoint, or lacks a run field.
RunCheckpoint read_run_checkpoint(const std::string& path);
// The newest sound checkpoint: `path`, or where it is missing or damaged (a warning says which
// and why), the one it replaced (io/checkpoint.hpp). Throws IoError naming both when neither reads.
RunCheckpoint read_sound_run_checkpoint(const std::string& path);

}  // namespace hf
