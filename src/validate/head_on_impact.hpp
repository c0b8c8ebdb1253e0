#pragma once
#include <array>
#include <string>
#include <vector>

#include "validate/validation_case.hpp"

namespace hf::validate {

// Damping ratios of the normal-impact cases (all below 1/sqrt 2, where the
// force-zero closed form holds).
inline constexpr std::array<double, 4> kImpactDampingRatios = {0.0, 0.1, 0.2, 0.4};

std::string gamma_label(double gamma);  // "g0.2"

// Two spheres head-on, frictionless: D = 1 and 1 (equal) and D = 1 and 2 (unequal).
std::vector<ValidationCase> head_on_cases();

}  // namespace hf::validate
