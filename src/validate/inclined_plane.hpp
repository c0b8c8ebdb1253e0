#pragma once
#include <vector>

#include "validate/validation_case.hpp"

namespace hf::validate {

// A sphere on a PlaneWall with gravity tilted by theta (the plane is z = 0,
// g = 10 (sin theta, 0, -cos theta)), started at rest in normal equilibrium
// with an unloaded tangential spring: rolling without slip, gross sliding,
// the slip threshold of the unloaded spring, and a rotation-locked sphere
// (inv_inertia = 0) that behaves as a block.
std::vector<ValidationCase> inclined_plane_cases();

}  // namespace hf::validate
