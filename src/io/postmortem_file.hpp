#pragma once
// The post-mortem frame of a run the watchdog stopped (sim/watchdog.hpp), beside the run file:
//
//   /config      the run's provenance, as run.h5's /config (io/config_attributes.hpp)
//   /postmortem  attributes: stage ("fill" | "discharge"), step (uint64), time (float64),
//                reason (what crossed which limit), message (the whole message of the run)
//   /grains      every grain alive at that step, rows sorted by id: id uint32 [n],
//                position, velocity, angular_velocity float64 [n,3], radius float64 [n]
#include <cstdint>
#include <map>
#include <string>

#include "core/config.hpp"
#include "core/particles.hpp"

namespace hf {

struct PostMortem {
  std::string stage, reason, message;
  std::uint64_t step = 0;
  double time = 0;
};

// `<run>.postmortem.h5` beside run_h5, or when that exists (an earlier run's), the first free
// `<run>.postmortem.2.h5`, `.3`, ...: never an existing file. Returns the path written.
std::string write_postmortem(const std::string& run_h5, const Config& config,
                             const std::map<std::string, std::string>& provenance, const Particles& grains,
                             const PostMortem& what);

}  // namespace hf
