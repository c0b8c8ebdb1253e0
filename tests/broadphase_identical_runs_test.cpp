// Contract: the broadphase strategy changes speed, never results. Two small
// simulations end in bitwise identical grain states whichever strategy runs
// them: grains falling into a box of plane walls, and a tiny hopper discharge
// (the use "compare broadphase strategies" is made for: analytic cone, plug
// pulled, grains removed below the outlet), both with pair-list rebuilds, slot
// re-ordering and removal. The pair list is sorted and exact, and pairs that do
// not touch add exact zeros.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <omp.h>

#include "bench/packing_generator.hpp"
#include "sim/fill.hpp"
#include "sim/sample.hpp"
#include "sim/simulation.hpp"
#include "walls/hopper_walls.hpp"
#include "walls/plane_wall.hpp"

namespace hf {
namespace {

struct RunResult {
  Particles grains;
  SimulationStats stats;
  std::size_t removed;
};

struct HopperRun {
  Particles grains;
  SimulationStats stats;
  std::uint64_t rebuilds_at_opening;
  std::vector<std::uint32_t> removed_ids;  // in removal order
  double removed_mass;
};

// 300 grains (COV 20 %) on the fill's lattice in a cone of outlet L = 5, 60 degrees, H = 6:
// 1500 steps of falling onto the plug, the plug pulled at t = 0, then 3500 steps of discharge
// with grains removed below z = -1 (the run's removal depth, scaled down).
HopperRun run_hopper(const std::string& strategy) {
  SampleSpec spec;
  spec.grains = 300;
  spec.cov = 0.2;
  spec.seed = 7;
  const Sample sample = draw_sample(spec);
  const Hopper hopper = Hopper::cone(5, 60, 6);
  double lattice_top = 0;
  Particles grains = place_in_hopper(sample.diameter, hopper, 1.0, lattice_top);
  SimulationSettings s;
  s.grain_law.kn = s.grain_law.kt = s.wall_law.kn = s.wall_law.kt = 2e4;  // softer: fewer steps per contact
  s.skin = 0.2;
  s.broadphase.strategy = strategy;
  const double removal_depth = 1, R = hopper.inlet_radius() + 5;  // bounds as the run sets them
  s.broadphase.world_min = Vec3(-R, -R, -removal_depth - 5) - Vec3::Constant(10);
  s.broadphase.world_max = Vec3(R, R, std::max(hopper.top(), lattice_top) + 5) + Vec3::Constant(10);
  s.dt = Simulation::shortest_contact_duration(grains, s.grain_law) / 25;
  Simulation sim(std::move(grains), s);
  sim.add_wall(hopper.wall());
  sim.add_wall(Hopper::plug());
  sim.advance(1500);
  const std::uint64_t rebuilds_at_opening = sim.stats().rebuilds;
  sim.remove_wall("plug");
  sim.set_removal_z(-removal_depth);
  sim.advance(3500);
  return {sim.grains(), sim.stats(), rebuilds_at_opening, sim.removed_ids(), sim.removed_mass()};
}

RunResult run(const std::string& strategy) {
  // 500 grains, COV 25 %, spread to twice the packing's height and thrown
  // down at 2 D/time so that they fall, collide and settle within the run.
  bench::Packing p = bench::dense_packing(500, 0.25, 42);
  for (std::size_t k = 0; k < p.grains.size(); ++k) {
    p.grains.position[k].z() = 2.0 * p.grains.position[k].z() + 0.5;
    p.grains.velocity[k] = Vec3(0.1 * std::sin(k), 0.1 * std::cos(k), -2.0);
  }
  SimulationSettings s;
  s.grain_law.kn = s.grain_law.kt = s.wall_law.kn = s.wall_law.kt = 2e4;  // softer: fewer steps per contact
  s.skin = 0.2;
  s.broadphase.strategy = strategy;
  s.broadphase.world_min = Vec3::Constant(-20);
  s.broadphase.world_max = Vec3::Constant(60);
  s.dt = Simulation::shortest_contact_duration(p.grains, s.grain_law) / 25;
  // Grains whose centre comes below 0.35 (the smaller ones, on the floor) are
  // removed at rebuilds: slots are compacted under the broadphase.
  s.removal_z = 0.35;
  Simulation sim(p.grains, s);
  const Vec3 lo = p.box_min, hi = p.box_max;
  sim.add_wall(std::make_unique<PlaneWall>("floor", lo, Vec3(0, 0, 1)));
  sim.add_wall(std::make_unique<PlaneWall>("x-", lo, Vec3(1, 0, 0)));
  sim.add_wall(std::make_unique<PlaneWall>("x+", hi, Vec3(-1, 0, 0)));
  sim.add_wall(std::make_unique<PlaneWall>("y-", lo, Vec3(0, 1, 0)));
  sim.add_wall(std::make_unique<PlaneWall>("y+", hi, Vec3(0, -1, 0)));
  sim.advance(15000);
  return {sim.grains(), sim.stats(), sim.removed_ids().size()};
}

bool bitwise_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(BroadphaseIdenticalRuns, EveryStrategyGivesTheSameGrainStates) {
  // One thread: results do not depend on the thread count (Simulation's
  // fixed-order gather), and on a loaded machine OpenMP barriers dominate a 500-grain step.
  omp_set_num_threads(1);
  const RunResult reference = run("brute");
  // The run must exercise what could differ: several rebuilds (hence re-orderings) and contacts.
  ASSERT_GE(reference.stats.rebuilds, 50u);
  ASSERT_GT(reference.stats.touching, 500u);
  ASSERT_GT(reference.removed, 0u);
  for (const char* strategy : {"dbvt", "sap", "grid"}) {
    SCOPED_TRACE(strategy);
    const RunResult r = run(strategy);
    EXPECT_EQ(r.stats.rebuilds, reference.stats.rebuilds);
    EXPECT_EQ(r.stats.pairs, reference.stats.pairs);
    EXPECT_EQ(r.removed, reference.removed);
    EXPECT_EQ(r.grains.id, reference.grains.id);
    EXPECT_TRUE(bitwise_equal(r.grains.position, reference.grains.position));
    EXPECT_TRUE(bitwise_equal(r.grains.velocity, reference.grains.velocity));
    EXPECT_TRUE(bitwise_equal(r.grains.angular_velocity, reference.grains.angular_velocity));
  }
}

TEST(BroadphaseIdenticalRuns, EveryStrategyGivesTheSameHopperDischarge) {
  omp_set_num_threads(1);
  const HopperRun reference = run_hopper("brute");
  // Not vacuous: the discharge itself rebuilds the pairs several times (slots compacted and
  // re-ordered under the broadphase), grains touch each other and the cone, and some leave.
  ASSERT_GE(reference.stats.rebuilds - reference.rebuilds_at_opening, 10u);
  ASSERT_GT(reference.stats.touching, 100u);
  ASSERT_GT(reference.stats.wall_touching, 0u);
  ASSERT_GE(reference.removed_ids.size(), 5u);
  ASSERT_LT(reference.removed_ids.size(), 300u);
  for (const char* strategy : {"dbvt", "sap", "grid"}) {
    SCOPED_TRACE(strategy);
    const HopperRun r = run_hopper(strategy);
    EXPECT_EQ(r.rebuilds_at_opening, reference.rebuilds_at_opening);
    EXPECT_EQ(r.stats.rebuilds, reference.stats.rebuilds);
    EXPECT_EQ(r.stats.pairs, reference.stats.pairs);
    EXPECT_EQ(r.removed_ids, reference.removed_ids);
    EXPECT_EQ(r.removed_mass, reference.removed_mass);
    EXPECT_EQ(r.grains.id, reference.grains.id);
    EXPECT_TRUE(bitwise_equal(r.grains.position, reference.grains.position));
    EXPECT_TRUE(bitwise_equal(r.grains.velocity, reference.grains.velocity));
    EXPECT_TRUE(bitwise_equal(r.grains.angular_velocity, reference.grains.angular_velocity));
  }
}

}  // namespace
}  // namespace hf
