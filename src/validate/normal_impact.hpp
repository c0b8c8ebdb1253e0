#pragma once
#include <string>
#include <vector>

#include "validate/validation_case.hpp"

namespace hf::validate {

// A frictionless normal impact run through the real engine (Simulation): two
// spheres head-on, or one sphere on a PlaneWall (second_diameter = 0).
struct NormalImpactSpec {
  double first_diameter = 1;
  double second_diameter = 1;  // 0: a plane wall instead of a second sphere
  double damping_ratio = 0;
  double kn = 1e5;
  double approach_speed = 1;
  // Steps per contact duration. 200: the dashpot-lag error (first order,
  // gamma w0 dt / 2 in the effective damping, see dashpot_lag.hpp) is then
  // <= 2.1e-3 in e for gamma <= 0.4 (7e-4 at 0.2), and Verlet's (w0 dt)^2
  // below 3e-4; at fewer than 100 steps the lag error passes 4e-3.
  int steps_per_contact = 200;
};

struct NormalImpactMeasurement {
  double restitution;  // separation / approach speed along the line of centres, after the contact
  double duration;     // from the first touch to the zero of the (unclamped) normal force
  double max_overlap;  // largest overlap, refined by a parabola through the three largest samples
  double momentum_drift;  // |P_end - P_start| / sum m|v| (two spheres only, else 0)
  double m_eff;
  double dt;
};

NormalImpactMeasurement run_normal_impact(const NormalImpactSpec& spec);

// Restitution, duration and maximum overlap against the force-zero closed
// form, with tolerances from dashpot_lag.hpp; momentum for two spheres.
std::vector<ValidationRow> normal_impact_rows(const std::string& case_name, const NormalImpactSpec& spec);

}  // namespace hf::validate
