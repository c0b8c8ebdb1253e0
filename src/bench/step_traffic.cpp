#include "bench/step_traffic.hpp"

#include <cstdint>

#include "broadphase/broadphase.hpp"
#include "contact/force_sums.hpp"
#include "contact/pair_forces.hpp"
#include "core/vec3.hpp"
#include "walls/wall.hpp"

namespace hf::bench {

// The terms follow Simulation::step, compute_forces and add_block_pair_forces
// pass by pass; when those change what they touch, change this with them.
std::vector<TrafficTerm> step_traffic(const StepCounts& c) {
  const double n = static_cast<double>(c.grains);
  const double pairs = static_cast<double>(c.pairs);
  const double touching = static_cast<double>(c.touching);
  const double crossing = static_cast<double>(c.crossing_pairs);
  const double crossing_touching = c.pairs > 0 ? crossing * touching / pairs : 0.0;
  const double candidates = static_cast<double>(c.wall_candidates);
  const double wall_touching = static_cast<double>(c.wall_touching);
  constexpr double vec = sizeof(Vec3), dbl = sizeof(double), u32 = sizeof(std::uint32_t);
  constexpr double rw = 2;  // read and written
  std::vector<TrafficTerm> t;
  auto add = [&t](const char* pass, const char* array, double bytes) { t.push_back({pass, array, bytes}); };

  // Kick, drift and displacement check, one pass over the grains.
  add("kick-drift", "velocity, angular_velocity, position (r+w)", n * 3 * rw * vec);
  add("kick-drift", "force, torque (r)", n * 2 * vec);
  add("kick-drift", "inv_mass, inv_inertia (r)", n * 2 * dbl);
  add("kick-drift", "pair-list reference positions (r)", n * vec);
  add("kick-drift", "position_radius.x (w)", n * vec);

  // Forces: per block, body forces, the touching search over the block's pairs,
  // the law on its touching pairs, then its wall contacts.
  add("forces", "mass (r)", n * dbl);
  add("forces", "velocity, angular_velocity (r)", n * 2 * vec);
  add("forces", "position_radius (r)", n * sizeof(PositionRadius));
  add("forces", "force sums (w, then r+w)", n * rw * sizeof(ForceSums));
  add("forces", "pair list (r)", pairs * sizeof(CandidatePair));
  add("forces", "spring_live (r+w)", pairs * rw * sizeof(std::uint8_t));
  add("forces", "crossing partners' position_radius (r)", crossing * sizeof(PositionRadius));
  add("forces", "touching list (w, r)", touching * rw * u32);
  add("forces", "dashpot (r), touching", touching * dbl);
  add("forces", "shear spring (r+w), touching", touching * rw * vec);
  add("forces", "crossing_slot (r), touching", touching * u32);
  add("forces", "crossing partners' velocity, angular_velocity (r)", crossing_touching * 2 * vec);
  add("forces", "crossing slots (w), touching crossing pairs (est.)", crossing_touching * sizeof(ForceSums));
  add("forces", "wall candidates' slot, position, radius (r), count (w)",
      candidates * (u32 + vec + dbl + sizeof(std::uint8_t)));
  // Every step the springs of the touch slots a candidate does not use are zeroed.
  add("forces", "wall springs of unused touch slots (w)", (candidates * kMaxWallTouches - wall_touching) * vec);
  add("forces", "wall touches (w, r), springs (r+w)", wall_touching * (rw * sizeof(WallTouch) + rw * vec));

  // Gather of the crossing slots, force and torque out, the closing half-kick.
  add("gather-kick", "force sums (r)", n * sizeof(ForceSums));
  add("gather-kick", "crossing_j_offset (r)", (n + 1) * u32);
  add("gather-kick", "crossing slots (r), all", crossing * sizeof(ForceSums));
  add("gather-kick", "radius, inv_mass, inv_inertia (r)", n * 3 * dbl);
  add("gather-kick", "force, torque (w)", n * 2 * vec);
  add("gather-kick", "coordination (w)", n * sizeof(std::uint16_t));
  add("gather-kick", "velocity, angular_velocity (r+w)", n * 2 * rw * vec);
  return t;
}

double total_bytes(const std::vector<TrafficTerm>& terms) {
  double s = 0;
  for (const auto& t : terms) s += t.bytes;
  return s;
}

}  // namespace hf::bench
