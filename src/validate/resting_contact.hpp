#pragma once
#include <vector>

#include "validate/validation_case.hpp"

namespace hf::validate {

// A sphere settled on a PlaneWall under gravity: overlap m g / kn.
std::vector<ValidationCase> resting_contact_cases();

}  // namespace hf::validate
