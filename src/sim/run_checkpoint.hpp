#pragma once
#include <cstdint>
#include <string>

#include "core/particles.hpp"
#include "sim/simulation.hpp"

namespace hf {

// A discharge checkpoint (HDF5): everything Simulation::restore needs to continue bit for
// bit, taken right after Simulation::checkpoint_boundary(): the grains as stored (slot order,
// force and torque included), the tangential springs, the rebuild counter, removed ids and
// mass, time and step. The output schedule is a function of the step alone, so the step is
// the scheduler's whole state. `config_key` ties the checkpoint to the run's config.
struct RunCheckpoint {
  std::string stage = "discharge";
  std::string config_key;
  std::uint64_t step = 0;
  double initial_mass = 0;
  std::size_t initial_grains = 0;
  Particles grains;
  Simulation::RestoredState state;
};

// Atomic: written beside `path` and renamed over it. Throws IoError.
// `history` must be Simulation::export_history() taken right BEFORE checkpoint_boundary():
// after the boundary's rebuild the engine's export drops the wall springs (the touch counts
// are reset until the next force evaluation; see /work/notes/hopper_requests.md). Before
// the boundary it is exactly the set of springs that the boundary's rebuild carries over.
void write_run_checkpoint(const std::string& path, const Simulation& sim, const TangentialHistory& history,
                          const RunCheckpoint& meta);
RunCheckpoint read_run_checkpoint(const std::string& path);

}  // namespace hf
