#pragma once
#include "core/vec3.hpp"
#include "sim/simulation.hpp"

namespace hf::bench {

// Plane walls on the sides of the box [lo, hi] (x-, x+, y-, y+), and on its
// floor when with_floor; the top stays open. Holds a generated packing where
// the benches step it.
void add_box_walls(Simulation& sim, const Vec3& lo, const Vec3& hi, bool with_floor);

}  // namespace hf::bench
