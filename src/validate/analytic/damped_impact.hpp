#pragma once

namespace hf::validate {

// A linear spring-dashpot contact m x'' + c x' + k x = 0 entered at x = 0 with
// x' = v0 > 0, c = 2 gamma sqrt(m k), that ends when the force k x + c x'
// (not the overlap) reaches zero: the law with its no-attraction clamp.
//
// With w0 = sqrt(k/m), wd = w0 sqrt(1 - gamma^2):
//   x(t)  = (v0/wd) exp(-gamma w0 t) sin(wd t)
//   F(t)  = m v0 w0 exp(-gamma w0 t) [ (w0/wd)(1 - 2 gamma^2) sin(wd t) + 2 gamma cos(wd t) ]
// F = 0 at tan(wd t*) = -2 gamma sqrt(1-gamma^2) / (1 - 2 gamma^2); writing gamma = sin(phi)
// the right side is -tan(2 phi), so wd t* = pi - 2 asin(gamma) (for gamma < 1/sqrt 2), and there
//   cos(wd t*) - gamma/sqrt(1-gamma^2) sin(wd t*) = -(1 - 2 gamma^2) - 2 gamma^2 = -1,
// so the restitution is e = -x'(t*)/v0 = exp(-gamma w0 t*):
//   e      = exp(-gamma (pi - 2 asin gamma) / sqrt(1 - gamma^2))
//   t*     = (pi - 2 asin gamma) / (w0 sqrt(1 - gamma^2))
// The overlap peaks where x' = 0, wd t_m = acos(gamma), at
//   x_max  = (v0/w0) exp(-gamma acos(gamma) / sqrt(1 - gamma^2)).
// (Schwager & Poeschel, Granular Matter 9 (2007) 465, give the same e.)
// The classical exp(-pi gamma / sqrt(1 - gamma^2)) ends the contact at zero
// overlap instead, with the spring pulling: not our law.
struct ImpactPrediction {
  double restitution;  // -x'(end)/v0
  double duration;     // time with a non-zero force
  double max_overlap;
};

// Closed form above; throws std::invalid_argument unless 0 <= gamma < 1/sqrt(2).
ImpactPrediction force_zero_impact(double m_eff, double k, double gamma, double v0);

// The classical zero-overlap restitution, only to show how far it is from ours.
double zero_overlap_restitution(double gamma);

// The same ODE integrated by classical RK4 with `steps` steps per undamped half
// period; the end is the root of the force, found by linear interpolation of
// the force between the two steps around its sign change (error O(h^2)). An
// independent check of the closed form, sharing no code with it or the engine.
ImpactPrediction integrate_impact_rk4(double m_eff, double k, double gamma, double v0, int steps);

}  // namespace hf::validate
