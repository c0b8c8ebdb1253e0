#pragma once
// Checkpoints: the complete state a stage needs to continue bit for bit, in one HDF5 file.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace hf {

struct Checkpoint {
  Particles particles;             // every array, in storage order, and next_id
  double time = 0;                 // simulated time of the state
  std::uint64_t step = 0;          // steps done in this stage
  std::string stage;               // "fill", "discharge", ...
  std::string config_ini;          // Config::to_ini() of the run, to refuse a resume under another config
  // Tangential springs keyed by grain ids (opaque here; see contact/tangential_history.hpp).
  std::vector<std::uint64_t> history_keys;
  std::vector<Vec3> history_values;
  // Anything else a stage keeps (wall histories, counters, RNG state, accumulators), by name.
  // Names: non-empty, without '/'.
  std::map<std::string, std::string> extra;
  std::map<std::string, std::vector<double>> real_arrays;
  std::map<std::string, std::vector<std::uint64_t>> int_arrays;
  std::map<std::string, std::vector<Vec3>> vec3_arrays;
};

// Writes atomically: built in memory, saved to a temporary file beside `path`, fsynced and renamed
// over `path`, so `path` always holds either the previous checkpoint or this one; a failed write
// (a full disk) leaves both checkpoints on disk as they were. The one it replaces
// is kept as previous_checkpoint_path(path), a fallback should the newer be damaged later.
// Throws IoError.
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);

// run.checkpoint.h5 -> run.checkpoint.previous.h5
std::string previous_checkpoint_path(const std::string& path);
// Either of the two is on disk.
bool checkpoint_exists(const std::string& path);
// Removes both.
void remove_checkpoints(const std::string& path);

// Reads a checkpoint back exactly (every double bit for bit). Throws IoError naming the file
// when it is missing, not a checkpoint, inconsistent (arrays of different lengths), truncated, or
// damaged (what it holds does not sum to the checksum it was written with).
Checkpoint read_checkpoint(const std::string& path);

}  // namespace hf
