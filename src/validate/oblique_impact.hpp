#pragma once
#include <string>
#include <vector>

#include "validate/validation_case.hpp"

namespace hf::validate {

// A sphere (D = 1) hitting a PlaneWall obliquely with friction, through the engine.
struct ObliqueImpactSpec {
  double kn = 1e5;
  double kt_over_kn = 1;
  double damping_ratio = 0.2;
  double friction = 0.3;
  double tangential_over_normal = 1;  // vt / vn at impact, tan of the incidence angle
  // 500 steps per contact: the first-order errors (dashpot lag, and where the
  // spring force is cut at the end of a sticking contact, half a step of it)
  // stay near 1e-4 of vt.
  int steps_per_contact = 500;
};

struct ObliqueImpactMeasurement {
  double normal_restitution, tangential_ratio, spin_ratio;
  double impulse_ratio;    // |J_t| / (mu J_n)
  double coulomb_excess;   // max over steps of (|F_t| - mu F_n) / (mu max F_n)
  double dt;
};

ObliqueImpactMeasurement run_oblique_impact(const ObliqueImpactSpec& spec);

// Engine against the independent RK4 reference (and, where they hold, the
// gross-sliding and sticking-limit closed forms); the Coulomb cap at every step.
std::vector<ValidationRow> oblique_impact_rows(const std::string& case_name, const ObliqueImpactSpec& spec);

std::vector<ValidationCase> oblique_impact_cases();

}  // namespace hf::validate
