// Eulerian transfer on prescribed grain fields: MLS reproduces linear fields, marks one-sided supports
// missing; the truncated Gaussian returns the solid fraction of a uniform lattice.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "eulerian_sampler.hpp"
#include "solid_fraction_kernel.hpp"

using namespace hf::analysis;

namespace {
// A jittered simple cubic block of grains [0, n)^3 * a with fields from the callbacks.
template <class V, class C>
Frame block(int n, double a, double jitter, double diameter, V velocity, C coordination) {
  Frame f;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = i * a + u(rng), y = j * a + u(rng), z = k * a + u(rng);
        const auto v = velocity(x, y, z);
        f.id.push_back(static_cast<std::uint32_t>(f.x.size()));
        f.x.push_back(x);
        f.y.push_back(y);
        f.z.push_back(z);
        f.vx.push_back(v[0]);
        f.vy.push_back(v[1]);
        f.vz.push_back(v[2]);
        f.coordination.push_back(coordination(x, y, z));
        f.volume.push_back(std::numbers::pi / 6 * diameter * diameter * diameter);
      }
  return f;
}
std::array<double, 3> linear_velocity(double x, double y, double z) {
  return {0.3 + 0.1 * x - 0.2 * y + 0.05 * z, -1.1 + 0.02 * x + 0.3 * z, -2 + 0.04 * x + 0.07 * y - 0.15 * z};
}
double linear_coordination(double x, double y, double z) { return 4 + 0.1 * x + 0.05 * y - 0.08 * z; }
}  // namespace

TEST(AnalysisMls, ReproducesLinearFieldsToRoundOff) {
  const Frame f = block(24, 1.0, 0.3, 1.0, linear_velocity, linear_coordination);
  EulerianSampler s{SamplerSettings{}};
  s.set_frame(f);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(6, 17);
  for (int k = 0; k < 50; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const PointValue p = s.at(x, y, z);
    const auto v = linear_velocity(x, y, z);
    EXPECT_NEAR(p.vx, v[0], 1e-11);
    EXPECT_NEAR(p.vy, v[1], 1e-11);
    EXPECT_NEAR(p.vz, v[2], 1e-11);
    EXPECT_NEAR(p.coordination, linear_coordination(x, y, z), 1e-11);
  }
}

TEST(AnalysisMls, AxisPathEqualsGeneralPath) {
  // The axis column is a shortcut for points at x = y = 0: same grains, same result.
  Frame f = block(20, 1.0, 0.3, 1.0, linear_velocity, linear_coordination);
  for (auto* c : {&f.x, &f.y})
    for (double& v : *c) v -= 9.5;
  EulerianSampler s{SamplerSettings{}};
  s.set_frame(f);
  for (double z : {5.0, 9.3, 14.0}) {
    const PointValue a = s.at(0, 0, z), b = s.on_axis(z);
    EXPECT_NEAR(a.vz, b.vz, 1e-12);
    EXPECT_NEAR(a.coordination, b.coordination, 1e-12);
    EXPECT_NEAR(a.solid_fraction, b.solid_fraction, 1e-12);
    EXPECT_EQ(a.neighbours, b.neighbours);
  }
}

TEST(AnalysisMls, OneSidedOrEmptySupportIsMissing) {
  const Frame f = block(20, 1.0, 0.3, 1.0, linear_velocity, linear_coordination);
  EulerianSampler s{SamplerSettings{}};
  s.set_frame(f);
  // Inside: present. 2 D above the top face (z = 19): the support is a thin cap below, so missing.
  EXPECT_TRUE(std::isfinite(s.at(10, 10, 10).vz));
  EXPECT_TRUE(std::isnan(s.at(10, 10, 21).vz));
  EXPECT_TRUE(std::isnan(s.at(10, 10, 21).coordination));
  // Far away: no grains at all.
  const PointValue far = s.at(10, 10, 60);
  EXPECT_TRUE(std::isnan(far.vx));
  EXPECT_EQ(far.neighbours, 0);
  EXPECT_EQ(far.solid_fraction, 0.0);
  // On a face the support is a half ball: weighted centroid at 0.25 R, accepted by the default 0.3.
  EXPECT_TRUE(std::isfinite(s.at(10, 10, 19).vz));
}

TEST(AnalysisSolidFraction, TruncatedKernelIntegratesToOne) {
  const TruncatedGaussianKernel k(2.0, 8.0);
  // Radial midpoint rule on 4 pi r^2 K(r) over [0, cut-off].
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * 8.0 / n;
    sum += 4 * std::numbers::pi * r * r * k.exact(r * r) * 8.0 / n;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  for (double r : {0.0, 1.3, 4.1, 7.9}) EXPECT_NEAR(k(r * r), k.exact(r * r), 1e-6 * k.exact(r * r));
  EXPECT_EQ(k(8.01 * 8.01), 0.0);
}

TEST(AnalysisSolidFraction, UniformLatticeReturnsItsSolidFraction) {
  // Simple cubic lattice of spacing 1.1 with spheres of diameter 1: phi = (pi/6) / 1.1^3 = 0.3934.
  const double a = 1.1, d = 1.0, phi = std::numbers::pi / 6 * d * d * d / (a * a * a);
  const Frame f = block(30, a, 0.0, d, linear_velocity, linear_coordination);
  EulerianSampler s{SamplerSettings{}};
  s.set_frame(f);
  // Interior: farther than the 8 D cut-off from every face of the block [0, 29 a].
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(8.5, 29 * a - 8.5);
  for (int k = 0; k < 30; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    EXPECT_NEAR(s.at(x, y, z).solid_fraction, phi, 0.01 * phi) << x << " " << y << " " << z;
  }
}

TEST(AnalysisSolidFraction, AxisScatterEqualsPointEvaluation) {
  // The recurrence along the axis and the tabulated kernel at single points agree (table error 1e-6).
  Frame f = block(22, 1.0, 0.3, 1.0, linear_velocity, linear_coordination);
  for (auto* c : {&f.x, &f.y})
    for (double& v : *c) v -= 10.3;
  EulerianSampler s{SamplerSettings{}};
  s.set_frame(f);
  const double h = 0.01;
  const std::size_t n = 2300;
  const auto phi = s.axis_solid_fraction(n, h);
  for (std::size_t k = 0; k < n; k += 37) EXPECT_NEAR(phi[k], s.on_axis(k * h).solid_fraction, 2e-6 * phi[k] + 1e-12) << k;
}
