#pragma once
#include <cstddef>
#include <cstdint>

#include "core/particles.hpp"

namespace hf::bench {

// Smallest diameter drawn (mean 1): the lognormal's tail below is re-drawn, so
// that the lightest grain (and with it the stable time step) stays bounded.
inline constexpr double kMinPackingDiameter = 0.2;

struct Packing {
  Particles grains;  // at rest, slots in Morton order as the Simulation keeps them
  Vec3 box_min, box_max;  // the box every sphere lies inside
  double volume_fraction = 0;
};

// Largest overlap left in a packing, as a fraction of the pair's radius sum.
inline constexpr double kOverlapTolerance = 1e-3;

// A random polydisperse packing of n spheres in a cube at volume fraction 0.5,
// reproducible from the seed on any platform (own RNG transforms, no std::
// distributions). Diameters: all 1 for cov = 0, otherwise lognormal with mean 1
// and coefficient of variation cov, values below kMinPackingDiameter re-drawn
// (the sample mean then sits slightly above 1: 1.02 at cov 0.8). Placement:
// random sequential addition, largest first, a sphere that finds no room in 30
// tries staying where it overlaps; then relaxation sweeps push overlapping
// pairs apart until no overlap exceeds kOverlapTolerance. Dense and random but
// not mechanically stable: settle it under gravity where that matters.
Packing dense_packing(std::size_t n, double cov, std::uint64_t seed);

}  // namespace hf::bench
