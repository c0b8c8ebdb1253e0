// The fill's product as docs/BENCHMARKS.md "The fill's cost" states its tolerance: the bulk
// solid fraction (grain volume by centre in 0.1 H..0.8 H over the hopper's volume there) and
// the free surface (median over 2 D columns of the highest grain top). On a known packing
// they return the packing's own numbers, and one grain lying on the heap moves the surface
// not at all (the pile top, the highest grain, moves by its height).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/pile_measure.hpp"

namespace hf {
namespace {

// A simple cubic lattice of spacing a, grains of diameter d, centres inside the cone and up
// to z_top: solid fraction (pi/6) d^3 / a^3 in the bulk.
Particles cubic_lattice_in(const Hopper& h, double a, double d, double z_top) {
  Particles p;
  const int half = static_cast<int>(h.inlet_radius() / a) + 1;
  for (int k = 0; a * (k + 0.5) <= z_top; ++k)
    for (int j = -half; j <= half; ++j)
      for (int i = -half; i <= half; ++i) {
        const Vec3 x((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
        if (std::hypot(x.x(), x.y()) < h.radius_at(x.z())) p.add(x, d, 1.0);
      }
  return p;
}

TEST(FillPileMeasure, ALatticeInTheReferenceConeGivesItsSolidFractionAndItsTopLayer) {
  const Hopper h = Hopper::cone(10, 70, 64);
  const double a = 1.0, d = 0.9;
  Particles p = cubic_lattice_in(h, a, d, 64);
  const PileMeasure m = measure_pile(p, h);
  const double phi = std::numbers::pi / 6 * d * d * d / (a * a * a);
  // Counting by centre: the lattice's density up to the cells cut by the wall (about 1 %).
  EXPECT_NEAR(m.solid_fraction, phi, 0.01 * phi);
  // The top layer's centres sit at 63.5: tops at 63.95 in every column.
  EXPECT_DOUBLE_EQ(m.surface, 63.5 + 0.5 * d);
  EXPECT_GT(m.columns, 300u);

  // A grain resting on the heap (and one flying above it) leave the surface where it was.
  p.add(Vec3(0.5, 0.5, 64.4), 1.0, 1.0);
  p.add(Vec3(3.5, 0.5, 70.0), 1.0, 1.0);
  EXPECT_DOUBLE_EQ(measure_pile(p, h).surface, 63.5 + 0.5 * d);
}

}  // namespace
}  // namespace hf
