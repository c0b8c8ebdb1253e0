#pragma once
#include "core/particles.hpp"
#include "walls/hopper_walls.hpp"

namespace hf {

// What a fill produces, in two numbers that do not hang on one grain (the pile top, the
// highest grain, does: a rattler or a grain resting on the heap moves it by a diameter).
// They are the fill's product for the tolerance of docs/BENCHMARKS.md "The fill's cost".
struct PileMeasure {
  // Solid volume of the grains whose centre lies in the band 0.1 H <= z <= 0.8 H, over the
  // hopper's volume in that band: the bulk packing, below the surface and above the plug.
  double solid_fraction = 0;
  // Median, over square columns of side 2 (in D) whose centre lies within 0.8 of the inlet
  // radius, of the highest grain top in the column: the level of the free surface.
  double surface = 0;
  std::size_t columns = 0;  // columns with a grain in them (the median's sample)
};

PileMeasure measure_pile(const Particles& grains, const Hopper& hopper);

}  // namespace hf
