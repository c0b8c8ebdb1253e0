// A contact whose grains lie in different blocks of the pair loop (its force
// reaches j through a crossing slot) acts exactly like one inside a block, and
// a slot left by a contact that has ended counts for nothing afterwards.
#include <gtest/gtest.h>

#include "sim/simulation.hpp"

namespace hf {
namespace {

// Slot 0 and slot kBlockGrains (blocks 0 and 1) collide obliquely; slots 1 and 2
// (both in block 0) do the same collision elsewhere; every other grain is far apart.
Particles two_collisions() {
  const Vec3 offset(1.02, 0.3, 0.0), approach(-1.0, 0.0, 0.0), spin(0.0, 0.0, 5.0);
  const Vec3 elsewhere(0.0, 20.0, 0.0);
  Particles p;
  p.add(Vec3::Zero(), 1.0, 1.0, Vec3::Zero(), spin);
  p.add(elsewhere, 1.0, 1.0, Vec3::Zero(), spin);
  p.add(elsewhere + offset, 1.0, 1.0, approach);
  for (std::uint32_t k = 3; k <= PairContacts::kBlockGrains; ++k) {
    if (k == PairContacts::kBlockGrains) {
      p.add(offset, 1.0, 1.0, approach);
      continue;
    }
    const double s = 3.0;  // apart by two diameters
    p.add(Vec3(-60.0 + s * (k % 40), -60.0 + s * ((k / 40) % 40), 30.0 + s * (k / 1600)), 1.0);
  }
  return p;
}

TEST(PairBlocksCrossing, ContactAcrossBlocksMatchesContactWithinABlockAndEndsCleanly) {
  SimulationSettings s;
  s.gravity = Vec3::Zero();
  s.reorder_every = 0;  // keep the slots as placed
  s.dt = 1e-5;
  Simulation sim(two_collisions(), s);
  const std::uint32_t b = PairContacts::kBlockGrains;
  ASSERT_EQ(sim.grains().size(), b + 1);
  const double m = sim.grains().mass[0];
  const Vec3 p_cross_before = m * (sim.grains().velocity[0] + sim.grains().velocity[b]);

  // Contact time pi / sqrt(kn / m_eff) is ~1.6e-3 (160 steps); they meet after ~2000
  // steps. Far past the end of the contact, a stale slot would keep pushing j.
  bool touched = false;
  for (int k = 0; k < 12000; ++k) {
    sim.step();
    touched = touched || sim.coordination()[b] > 0;
  }
  ASSERT_TRUE(touched) << "the crossing pair never touched";
  ASSERT_EQ(sim.coordination()[b], 0) << "the collision should be over";

  const Particles& g = sim.grains();
  // Momentum of the crossing pair is conserved to round-off (a stale force on j would break it).
  const Vec3 p_cross_after = m * (g.velocity[0] + g.velocity[b]);
  EXPECT_LT((p_cross_after - p_cross_before).norm(), 1e-12 * p_cross_before.norm());
  // Same collision, same outcome: the two pairs differ only by where they are (round-off).
  const double tol = 1e-9;
  EXPECT_LT((g.velocity[b] - g.velocity[2]).norm(), tol);
  EXPECT_LT((g.velocity[0] - g.velocity[1]).norm(), tol);
  EXPECT_LT((g.angular_velocity[b] - g.angular_velocity[2]).norm(), tol);
  EXPECT_LT((g.angular_velocity[0] - g.angular_velocity[1]).norm(), tol);
  // The collision did something: it pushed i along, slowed j, and friction changed the spins.
  EXPECT_LT(g.velocity[0].x(), -0.1);
  EXPECT_GT(g.velocity[b].x(), -0.9);
  EXPECT_GT((g.angular_velocity[0] - Vec3(0, 0, 5.0)).norm(), 1e-3);
  EXPECT_GT(g.angular_velocity[b].norm(), 1e-3);
}

}  // namespace
}  // namespace hf
