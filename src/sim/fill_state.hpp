#pragma once
#include <map>
#include <optional>
#include <string>

#include "core/config.hpp"
#include "sim/fill.hpp"

namespace hf {

// The settled packing saved by the fill (fill.state, default fill.h5 beside output.file),
// so that several discharges start from one fill. The file is keyed by a 64-bit FNV-1a
// hash of every resolved config value that changes the fill: all sample.*, fill.* (but
// fill.state), hopper.* (but hopper.removal_depth), contact.*, broadphase.*, world.gravity,
// and the bytes of the mesh file when there is one. A run whose key matches the file's
// `fill.key` attribute reuses it; otherwise it fills again and replaces the file.
//
// Layout: /grains/{diameter [N], position, velocity, angular_velocity [N,3]} float64 in id
// order, root attributes fill.key and the fill's numbers (fill.time, fill.steps, ...).
std::string fill_key(const Config& config);
std::string fill_state_path(const Config& config);  // fill.state or fill.h5 beside output.file

struct FillState {
  Particles grains;
  std::map<std::string, std::string> info;  // fill.* numbers as written (provenance for /config)
};

// Written to a temporary file then renamed over `path`. Throws IoError.
void write_fill_state(const std::string& path, const std::string& key, const FillResult& fill,
                      const std::map<std::string, std::string>& info, double density);
// A packing file of the same layout from any grains (in their slot order), e.g. the state of a
// run's frame (analysis/tools/frame_to_packing.cpp); `info` becomes root attributes.
void write_packing(const std::string& path, const Particles& grains, const std::map<std::string, std::string>& info,
                   double density);
// The state when `path` exists and its key matches; nullopt when absent or keyed otherwise.
std::optional<FillState> read_fill_state(const std::string& path, const std::string& key, double density);
// Any such file, whatever its key (a packing shipped or made by another config, given as
// sample.source); its fill.key stays in `info`. Throws IoError naming the file.
FillState read_packing(const std::string& path, double density);

}  // namespace hf
