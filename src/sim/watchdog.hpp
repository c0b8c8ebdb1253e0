#pragma once
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "broadphase/broadphase.hpp"
#include "contact/pair_contacts.hpp"
#include "core/particles.hpp"

namespace hf {

// The limits past which a step is a blow-up (a time step too large for the stiffness, grains
// passing through each other, a NaN) rather than physics, so the run stops there instead of
// spending hours integrating garbage. The defaults of a bare Simulation (benches, validation)
// stop only on non-finite positions and velocities; `hopperflow run` sets the config's limits.
struct WatchdogLimits {
  // Speeds beyond max_speed_factor times the free-fall scale sqrt(v0^2 + 2 |g| drop_length)
  // (v0: the fastest grain when the Simulation is made; never below kSlowestFreeFall) stop the
  // run. The Simulation derives max_speed from these.
  double max_speed_factor = std::numeric_limits<double>::infinity();
  double drop_length = 0;               // the longest fall the world allows (D)
  std::string factor_rule;              // where the factor comes from, for the message
  double max_speed = std::numeric_limits<double>::infinity();
  std::string speed_rule;               // how max_speed was derived, for the message
  double max_overlap_fraction = std::numeric_limits<double>::infinity();  // of the smaller radius
  std::string overlap_rule;             // the config key, for the message
  std::uint64_t overlap_check_every = 0;  // steps between overlap checks (0: none)
  std::string stage = "run";            // named in the message: "fill" or "discharge"
};

// The speed of a fall through one diameter under the unit gravity 10: the scale of a world
// without gravity, or of grains at rest with nowhere to fall, so that such a world has a limit.
inline constexpr double kSlowestFreeFall = 4.47213595499958;  // sqrt(2 * 10 * 1)

// Fills in max_speed and speed_rule from the factor, the drop length, the gravity and the grains,
// unless max_speed is already set (a stage that resumes derives it from its first grains).
void derive_speed_limit(WatchdogLimits& limits, const Particles& grains, double gravity);

// Thrown by Simulation::step when a limit is crossed. The grains are copied as they were at
// that step so that the caller can write them out (the post-mortem frame).
struct BlowUp : std::runtime_error {
  BlowUp(const std::string& message, std::string reason, Particles grains, std::uint64_t step, double time,
         std::string stage);
  std::string reason;  // one line: what crossed which limit, without the where and when
  Particles grains;
  std::uint64_t step;
  double time;
  std::string stage;
};

// Called once the integrator has flagged a grain with a non-finite position or velocity or a
// speed above the limit: names the first non-finite grain by id, else the fastest one.
[[noreturn]] void throw_speed_blow_up(const Particles& grains, const WatchdogLimits& limits, std::uint64_t step,
                                      double time);

// The largest overlap of the pair list and the wall touches, as a fraction of the smaller radius
// (a wall's: the grain's radius); throws BlowUp naming the worst contact when it is beyond the
// limit. `wall_names[w]` names wall w.
double check_overlaps(const Particles& grains, const std::vector<CandidatePair>& pairs,
                      const std::vector<WallContacts>& walls, const std::vector<std::string>& wall_names,
                      const WatchdogLimits& limits, std::uint64_t step, double time);

}  // namespace hf
