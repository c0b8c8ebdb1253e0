#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "broadphase/broadphase.hpp"
#include "broadphase/neighbor_list.hpp"
#include "contact/contact_law.hpp"
#include "contact/pair_contacts.hpp"
#include "contact/pair_forces.hpp"
#include "contact/tangential_history.hpp"
#include "core/particles.hpp"
#include "sim/watchdog.hpp"
#include "walls/wall.hpp"

namespace hf {

struct SimulationSettings {
  ContactLaw grain_law;             // grain-grain contacts
  ContactLaw wall_law;              // grain-wall contacts (usually the same but for friction)
  double dt = 1e-5;                 // time step
  Vec3 gravity = Vec3(0, 0, -10);
  double skin = 0.2;                // neighbour-list skin (D); rebuild after a grain moved skin/2
  BroadphaseOptions broadphase;     // strategy and world bounds
  double drag = 0;                  // viscous drag rate (1/time) on every grain: filling only
  double removal_z = -std::numeric_limits<double>::infinity();  // grains below are removed at rebuilds
  int reorder_every = 8;            // space-filling-curve re-ordering every n-th rebuild (0: never)
  WatchdogLimits watchdog;          // step() throws BlowUp beyond these (NaN and Inf always)
};

// Counters for benches and logs.
struct SimulationStats {
  std::uint64_t rebuilds = 0;
  std::size_t pairs = 0;          // candidate pairs in the current list
  std::size_t crossing_pairs = 0;   // of those, pairs whose j is in a later block (one slot each)
  std::size_t wall_candidates = 0;  // grain-wall candidates of the current list, all walls
  std::size_t touching = 0;       // grain-grain contacts at the last force evaluation
  std::size_t wall_touching = 0;  // grain-wall contacts at the last force evaluation
  double broadphase_seconds = 0;  // wall-clock spent rebuilding pair lists
  double largest_overlap_fraction = 0;  // at the watchdog's overlap checks, of the smaller radius
};

// The DEM engine: grains, walls, the contact law and the explicit integrator.
//
// Each step (velocity Verlet, the kick-drift-kick form):
//   v += dt/2 F/m, w += dt/2 T/I;  x += dt v;
//   [rebuild pairs if some grain moved > skin/2 since the last rebuild];
//   F, T = contact forces at the new positions (velocities at the half step) + gravity;
//   v += dt/2 F/m, w += dt/2 T/I.
// Forces are summed per grain in an order fixed by the pair list and the
// blocks of PairContacts, not by the threads, so results are bitwise identical
// for any thread count.
class Simulation {
 public:
  // Throws std::invalid_argument when dt exceeds the stability limit of the
  // stiffest, lightest contact (the message gives the limit); warns through
  // hf::log when a contact is resolved with fewer than 20 steps.
  // The watchdog's speed limit is derived here from its factor and the grains as given.
  Simulation(Particles grains, SimulationSettings settings);
  ~Simulation();

  void add_wall(std::unique_ptr<Wall> wall);
  void remove_wall(const std::string& name);  // e.g. the plug at the opening
  const std::vector<std::unique_ptr<Wall>>& walls() const { return walls_; }

  // Throws BlowUp (sim/watchdog.hpp) when a grain's position or velocity is not finite, a
  // grain is faster than settings().watchdog.max_speed, or, every overlap_check_every steps,
  // a contact overlaps by more than max_overlap_fraction; the grains are then as they were at
  // the failing step, and the Simulation must not be stepped again.
  void step();
  void advance(std::uint64_t steps);

  double time() const { return time_; }
  void set_time(double t) { time_ = t; }
  std::uint64_t step_count() const { return step_count_; }
  const SimulationSettings& settings() const { return settings_; }
  void set_drag(double drag) { settings_.drag = drag; }
  void set_removal_z(double z) { settings_.removal_z = z; invalidate_pairs(); }

  const Particles& grains() const { return grains_; }
  // For callers that move, add or remove grains between steps; call invalidate_pairs() after.
  Particles& mutable_grains() { return grains_; }
  void invalidate_pairs() { pairs_valid_ = false; }

  // Grain-grain contacts per slot at the last force evaluation.
  const std::vector<std::uint16_t>& coordination() const { return coordination_; }
  // Ids of grains removed below removal_z, in removal order, with their mass.
  const std::vector<std::uint32_t>& removed_ids() const { return removed_ids_; }
  double removed_mass() const { return removed_mass_; }

  const SimulationStats& stats() const { return stats_; }

  // Checkpoints, at any step: the grains as they are (slot order, force and
  // torque: the first half-kick after resuming needs them), the springs, the
  // counters below and the positions the pair list was built from. restore()
  // on a Simulation made from those grains (walls added) rebuilds that very
  // pair list and its wall candidates from those positions, without removal or
  // re-ordering, so the Verlet criterion, the next rebuild and everything after
  // continue bit for bit as if the run had not stopped.
  TangentialHistory export_history() const;  // live springs, keyed by grain ids
  std::uint64_t rebuild_count() const { return stats_.rebuilds; }
  // False before the first step and after invalidate_pairs(): no checkpoint then.
  bool pairs_valid() const { return pairs_valid_; }
  // Positions by slot at the last rebuild.
  const std::vector<Vec3>& pair_reference() const { return neighbors_.reference(); }
  struct RestoredState {
    double time = 0;
    std::uint64_t step_count = 0;
    std::uint64_t rebuilds_at_checkpoint = 0;
    std::vector<Vec3> pair_reference;  // by slot, one per grain
    TangentialHistory history;
    std::vector<std::uint32_t> removed_ids;
    double removed_mass = 0;
  };
  // Throws std::invalid_argument unless pair_reference holds one position per grain.
  void restore(const RestoredState& state);

  // The largest stable dt for these grains and laws, and the contact duration
  // of the lightest pair (for the steps-per-contact warning).
  static double stable_time_step(const Particles& grains, const ContactLaw& grain, const ContactLaw& wall);
  static double shortest_contact_duration(const Particles& grains, const ContactLaw& law);

 private:
  void rebuild_pairs();
  // The pair list, dashpots and wall candidates of `at_rebuild` (grains_, or
  // grains_ at the positions of their last rebuild), springs zeroed; the pair
  // loop starts from the current positions.
  void build_pairs(const Particles& at_rebuild);
  // Forces and torques at the current state; then, unless half_kick is 0,
  // v += half_kick F/m and w += half_kick T/I.
  void compute_forces(double half_kick);
  void remove_fallen();
  void import_history(const TangentialHistory& history);
  void set_pair_springs(const TangentialHistory& history);

  Particles grains_;
  SimulationSettings settings_;
  std::vector<std::unique_ptr<Wall>> walls_;
  NeighborList neighbors_;
  PairContacts pairs_;
  std::vector<PositionRadius> position_radius_;
  std::vector<ForceSums> force_sums_;  // the force pass's per-grain sums, copied out by its gather
  std::uint64_t force_evaluations_ = 0;  // stamps the crossing slots (see ForceSums)
  std::vector<WallContacts> wall_contacts_;  // one per wall
  std::vector<std::uint16_t> coordination_;
  std::vector<std::uint32_t> removed_ids_;
  double removed_mass_ = 0;
  double time_ = 0;
  std::uint64_t step_count_ = 0;
  bool pairs_valid_ = false;
  SimulationStats stats_;
};

}  // namespace hf
