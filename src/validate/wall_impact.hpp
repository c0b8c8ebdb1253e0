#pragma once
#include <vector>

#include "validate/validation_case.hpp"

namespace hf::validate {

// A sphere (D = 1) on a PlaneWall, normal incidence, frictionless: m_eff = m.
std::vector<ValidationCase> wall_impact_cases();

}  // namespace hf::validate
