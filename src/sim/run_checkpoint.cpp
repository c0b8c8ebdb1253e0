#include "sim/run_checkpoint.hpp"

#include <stdexcept>

#include <filesystem>

#include "core/log.hpp"
#include "io/checkpoint.hpp"
#include "io/io_error.hpp"

namespace hf {

namespace {
// Scalars go in one-element arrays rather than `extra` text: doubles then round-trip bit for bit
// without a text format to get right.
constexpr const char* kRebuilds = "rebuilds";
constexpr const char* kInitialGrains = "initial_grains";
constexpr const char* kRemovedIds = "removed_ids";
constexpr const char* kWallKeys = "wall_keys";
constexpr const char* kRemovedMass = "removed_mass";
constexpr const char* kInitialMass = "initial_mass";
constexpr const char* kWallShear = "wall_shear";
constexpr const char* kPairReference = "pair_reference";
constexpr const char* kWallSeconds = "wall_seconds";
// The key is a hash that leaves run.threads out (a resume may change the thread count), so it is
// not Checkpoint::config_ini, which is a whole config.
constexpr const char* kConfigKey = "config_key";

template <class Map>
const typename Map::mapped_type& field(const Map& m, const char* name, const std::string& path) {
  const auto it = m.find(name);
  if (it == m.end()) throw IoError(path + ": not a run checkpoint (no '" + name + "')");
  return it->second;
}
template <class T>
T single(const std::vector<T>& v, const char* name, const std::string& path) {
  if (v.size() != 1) throw IoError(path + ": run checkpoint field '" + name + "' is not a single value");
  return v[0];
}
}  // namespace

void write_run_checkpoint(const std::string& path, const Simulation& sim, const RunCheckpoint& meta) {
  if (!sim.pairs_valid())
    throw std::logic_error(path + ": a checkpoint is taken after a step (the pair list is not built)");
  Checkpoint c;
  c.particles = sim.grains();
  c.time = sim.time();
  c.step = sim.step_count();
  c.stage = meta.stage;
  TangentialHistory h = sim.export_history();
  // Pair and wall keys can collide (both are a small number << 32 | a grain id), so the wall
  // springs get their own arrays.
  c.history_keys = std::move(h.pair_keys);
  c.history_values = std::move(h.pair_shear);
  c.int_arrays[kWallKeys] = std::move(h.wall_keys);
  c.vec3_arrays[kWallShear] = std::move(h.wall_shear);
  c.extra[kConfigKey] = meta.config_key;
  c.int_arrays[kRebuilds] = {sim.rebuild_count()};
  c.vec3_arrays[kPairReference] = sim.pair_reference();
  c.real_arrays[kWallSeconds] = {meta.wall_seconds};
  c.int_arrays[kInitialGrains] = {meta.initial_grains};
  c.int_arrays[kRemovedIds].assign(sim.removed_ids().begin(), sim.removed_ids().end());
  c.real_arrays[kRemovedMass] = {sim.removed_mass()};
  c.real_arrays[kInitialMass] = {meta.initial_mass};
  write_checkpoint(path, c);
}

RunCheckpoint read_run_checkpoint(const std::string& path) {
  Checkpoint c = read_checkpoint(path);
  RunCheckpoint r;
  r.stage = c.stage;
  r.config_key = field(c.extra, kConfigKey, path);
  r.step = c.step;
  r.initial_mass = single(field(c.real_arrays, kInitialMass, path), kInitialMass, path);
  r.initial_grains = single(field(c.int_arrays, kInitialGrains, path), kInitialGrains, path);
  r.state.time = c.time;
  r.state.step_count = c.step;
  r.state.rebuilds_at_checkpoint = single(field(c.int_arrays, kRebuilds, path), kRebuilds, path);
  r.state.removed_mass = single(field(c.real_arrays, kRemovedMass, path), kRemovedMass, path);
  const auto& removed = field(c.int_arrays, kRemovedIds, path);
  r.state.removed_ids.assign(removed.begin(), removed.end());
  TangentialHistory& h = r.state.history;
  h.pair_keys = std::move(c.history_keys);
  h.pair_shear = std::move(c.history_values);
  h.wall_keys = field(c.int_arrays, kWallKeys, path);
  h.wall_shear = field(c.vec3_arrays, kWallShear, path);
  if (h.wall_keys.size() != h.wall_shear.size())
    throw IoError(path + ": run checkpoint wall springs: " + std::to_string(h.wall_keys.size()) + " keys and " +
                  std::to_string(h.wall_shear.size()) + " values");
  // Checkpoints written before the reference was stored were taken right after a rebuild
  // (the reference was the positions themselves) and count that rebuild.
  const auto ref = c.vec3_arrays.find(kPairReference);
  r.state.pair_reference = ref != c.vec3_arrays.end() ? ref->second : c.particles.position;
  if (r.state.pair_reference.size() != c.particles.size())
    throw IoError(path + ": run checkpoint pair_reference has " + std::to_string(r.state.pair_reference.size()) +
                  " positions for " + std::to_string(c.particles.size()) + " grains");
  const auto ws = c.real_arrays.find(kWallSeconds);
  if (ws != c.real_arrays.end()) r.wall_seconds = single(ws->second, kWallSeconds, path);
  r.grains = std::move(c.particles);
  return r;
}

RunCheckpoint read_sound_run_checkpoint(const std::string& path) {
  const std::string previous = previous_checkpoint_path(path);
  std::string why = path + ": no such checkpoint";
  if (std::filesystem::exists(path)) {
    try {
      return read_run_checkpoint(path);
    } catch (const IoError& e) {
      why = e.what();
    }
  }
  if (!std::filesystem::exists(previous)) throw IoError(why + "; no previous checkpoint " + previous + " to fall back on");
  try {
    RunCheckpoint r = read_run_checkpoint(previous);
    log_warning(why + "; resuming from the previous checkpoint " + previous + " (step " + std::to_string(r.step) +
                ")");
    return r;
  } catch (const IoError& e) {
    throw IoError(why + "; and the previous: " + e.what());
  }
}

}  // namespace hf
