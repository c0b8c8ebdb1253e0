// The analytic cone wall: exact closest points (against a brute-force search of
// the surface), and a grain at rest on the inclined wall (force balance).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim/simulation.hpp"
#include "walls/analytic_cone_wall.hpp"
#include "walls/plane_wall.hpp"

namespace hf {
namespace {

constexpr double kPi = std::numbers::pi;

// Brute force: the nearest of a grid of surface points (theta, z), zoomed 6 times
// around the best sample; independent of the meridian-plane argument of the wall.
double brute_force_distance(const AnalyticConeWall& cone, const Vec3& p) {
  const double z0 = cone.z_bottom(), z1 = cone.z_top();
  double th_lo = -kPi, th_hi = kPi, z_lo = z0, z_hi = z1;
  double best = std::numeric_limits<double>::infinity();
  for (int level = 0; level < 6; ++level) {
    const int n = 200;
    double best_th = 0, best_z = 0;
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b) {
        const double th = th_lo + (th_hi - th_lo) * a / n, z = z_lo + (z_hi - z_lo) * b / n;
        const double r = cone.radius_at(z);
        const double d = (p - Vec3(r * std::cos(th), r * std::sin(th), z)).norm();
        if (d < best) best = d, best_th = th, best_z = z;
      }
    const double dth = 2 * (th_hi - th_lo) / n, dz = 2 * (z_hi - z_lo) / n;
    th_lo = best_th - dth, th_hi = best_th + dth;
    z_lo = std::max(z0, best_z - dz), z_hi = std::min(z1, best_z + dz);
  }
  return best;
}

TEST(HopperConeWall, ClosestPointMatchesBruteForceSearchInsideOutsideAndAtBothRims) {
  const AnalyticConeWall cone("cone", 5.0, 70.0, 30.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> points = {
      {0.3, 0.2, -2.0},   // below the outlet: nearest is the outlet rim circle
      {4.0, 1.0, -0.5},   // just under the rim
      {20.0, 3.0, 36.0},  // above the inlet: the inlet rim
      {9.0, -2.0, 12.0},  // inside, near the wall
      {15.0, 9.0, 5.0},   // outside the shell
  };
  for (int k = 0; k < 25; ++k) {
    const double th = 2 * kPi * u(rng), z = -5 + 40 * u(rng), rho = 20 * u(rng);
    points.emplace_back(rho * std::cos(th), rho * std::sin(th), z);
  }
  for (const Vec3& p : points) {
    const Vec3 c = cone.closest_point(p);
    // The point is on the surface ...
    EXPECT_NEAR(std::hypot(c.x(), c.y()), cone.radius_at(c.z()), 1e-12);
    EXPECT_GE(c.z(), cone.z_bottom());
    EXPECT_LE(c.z(), cone.z_top());
    // ... and no sampled surface point is nearer; the finest sampling gets within 1e-6 of it.
    const double exact = (p - c).norm();
    const double brute = brute_force_distance(cone, p);
    EXPECT_LE(exact, brute + 1e-12) << p.transpose();
    EXPECT_NEAR(exact, brute, 1e-6) << p.transpose();
  }
}

TEST(HopperConeWall, TouchOfAGrainAgainstTheFaceHasTheFaceNormalAndDepth) {
  const double alpha = 60 * kPi / 180;
  const AnalyticConeWall cone("cone", 3.0, 60.0, 20.0);
  // Inward face normal in the meridian plane of +x: (-sin a, 0, cos a).
  const Vec3 n(-std::sin(alpha), 0, std::cos(alpha));
  const double z = 8, r = 0.5, depth = 1e-3;
  const Vec3 x = Vec3(cone.radius_at(z), 0, z) + (r - depth) * n;
  WallCandidates c;
  std::vector<Vec3> pos = {x};
  std::vector<double> rad = {r};
  cone.find_candidates(pos, rad, 0.1, c);
  ASSERT_EQ(c.grain.size(), 1u);
  std::vector<WallTouch> touches(kMaxWallTouches);
  std::vector<std::uint8_t> count(1);
  cone.find_touches(pos, rad, c, touches, count);
  ASSERT_EQ(count[0], 1);
  EXPECT_NEAR(touches[0].overlap, depth, 1e-12);
  EXPECT_NEAR((touches[0].normal - n).norm(), 0, 1e-12);
}

// A frictionless grain pushed by tilted gravity g = 10 (sin t, 0, -cos t) into the
// corner between the plug (z = 0) and the 70-degree wall near the outlet rim comes to
// rest where the two normal forces balance its weight:
//   N_wall sin(a) = m g sin(t),  N_plug + N_wall cos(a) = m g cos(t),
// each N = kn * overlap (no friction: rolling cannot matter).
TEST(HopperConeWall, GrainRestingInTheConeUnderGravityIsInForceBalance) {
  omp_set_num_threads(1);
  const double a_deg = 70, a = a_deg * kPi / 180, t = 30 * kPi / 180, kn = 1e5, g = 10;
  const double R0 = 5, H = 20, r = 0.5, m = kPi / 6;
  const double n_wall = m * g * std::sin(t) / std::sin(a), n_plug = m * g * std::cos(t) - n_wall * std::cos(a);
  ASSERT_GT(n_plug, 0);
  Particles p;
  p.add(Vec3(R0 - 0.5, 0, r), 1.0);  // clear of the wall; tilted gravity slides it into the corner
  SimulationSettings s;
  s.dt = 1e-4;
  s.gravity = Vec3(g * std::sin(t), 0, -g * std::cos(t));
  s.grain_law = {kn, kn, 0.2, 0.0};
  s.wall_law = s.grain_law;
  Simulation sim(std::move(p), s);
  sim.add_wall(std::make_unique<AnalyticConeWall>("hopper", R0, a_deg, H));
  sim.add_wall(std::make_unique<PlaneWall>("plug", Vec3::Zero(), Vec3(0, 0, 1)));
  sim.advance(20000);  // 2 time units: the contacts' oscillations (period ~0.014) long damped
  const auto& grains = sim.grains();
  EXPECT_LT(grains.force[0].norm(), 1e-6 * m * g);
  EXPECT_LT(grains.velocity[0].norm(), 1e-6);
  EXPECT_EQ(sim.stats().wall_touching, 2u);
  // Depths against the plug and the cone give the two normal forces.
  const Vec3 x = grains.position[0];
  const AnalyticConeWall cone("probe", R0, a_deg, H);
  const double wall_depth = r - (x - cone.closest_point(x)).norm();
  EXPECT_NEAR(kn * wall_depth, n_wall, 1e-6 * m * g);
  EXPECT_NEAR(kn * (r - x.z()), n_plug, 1e-6 * m * g);
  // The wall pushes along its inward normal (-sin a, 0, cos a) in the grain's meridian plane.
  const Vec3 normal = (x - cone.closest_point(x)).normalized();
  EXPECT_NEAR(normal.x(), -std::sin(a), 1e-6);
  EXPECT_NEAR(normal.z(), std::cos(a), 1e-6);
}

}  // namespace
}  // namespace hf
