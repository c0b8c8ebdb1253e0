// The time-step contract of the engine: a step beyond the stability limit of the stiffest,
// lightest contact is refused with the limit in the message; the limit is the closed form
// 2/omega with omega_t = sqrt(7 k_t / (2 m_eff)) for the tangential mode of solid spheres.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "broadphase/bullet_self_check.hpp"
#include "sim/simulation.hpp"

namespace {

hf::Particles two_grains(double d_small) {
  hf::Particles p;
  p.add(hf::Vec3(0, 0, 0), 1.0);
  p.add(hf::Vec3(3, 0, 0), d_small);
  return p;
}

}  // namespace

TEST(TimeStepLimit, LightestGrainsTangentialModeSetsTheClosedFormLimit) {
  hf::ContactLaw law;  // kn = kt = 1e5, gamma 0.2
  const double d = 0.3;
  const double m = std::numbers::pi * d * d * d / 6;
  // Two lightest grains: m_eff = m/2; tangential omega^2 = 3.5 kt / m_eff exceeds the
  // damped normal mode's, and the wall (m_eff = m) is softer.
  const double expected = 2.0 / std::sqrt(3.5 * law.kt / (0.5 * m));
  EXPECT_NEAR(hf::Simulation::stable_time_step(two_grains(d), law, law), expected, 1e-15 * expected);
}

TEST(TimeStepLimit, StepBeyondTheLimitIsRefusedWithTheLimitInTheMessage) {
  hf::SimulationSettings s;
  const hf::Particles grains = two_grains(0.3);
  const double limit = hf::Simulation::stable_time_step(grains, s.grain_law, s.wall_law);
  s.dt = 1.01 * limit;
  try {
    hf::Simulation sim(grains, s);
    FAIL() << "dt above the stability limit was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("stability limit"), std::string::npos) << what;
  }
  s.dt = 0.99 * limit;
  EXPECT_NO_THROW(hf::Simulation(grains, s));
}

TEST(BulletPrecision, LinkedLibraryReturnsTheExactBoxOfAKnownSphere) {
  EXPECT_NO_THROW(hf::check_bullet_precision());
}
