#pragma once
#include "validate/analytic/damped_impact.hpp"

namespace hf::validate {

// The leading time-step error of the engine on a damped contact, used as the
// derived part of the tolerances.
//
// Velocity Verlet (kick-drift-kick) evaluates the force at x(t+dt) with the
// half-step velocity v(t+dt/2) ~ v(t+dt) - (dt/2) a, so the dashpot pushes
// with c v - (c dt/2) a: to first order the contact behaves like one of mass
//   m' = m (1 - eps),  eps = c dt / (2 m) = gamma w0 dt,
// with the same c and k (so gamma' = gamma / sqrt(1 - eps), w0' = w0 / sqrt(1 - eps)).
// This returns the closed form for that contact: the engine's first-order
// prediction. For gamma = 0 it equals the exact one, and the scheme's error is
// the symmetric Verlet O((w0 dt)^2).
ImpactPrediction dashpot_lag_prediction(double m_eff, double k, double gamma, double v0, double dt);

// Tolerance on a relative error: the first-order lag error |lag/exact - 1|
// plus (w0 dt)^2 / 4 for velocity Verlet's second-order error. On a harmonic
// oscillator Verlet conserves the shadow energy v^2/2 + w^2 x^2 (1 - (w dt)^2/4)/2,
// so the position amplitude is off by (w dt)^2/8 relative and the period by
// (w dt)^2/24; the allowance is twice the largest of these, for the contact's
// non-smooth ends.
double verlet_impact_tolerance(double exact, double lag, double omega0_dt);

}  // namespace hf::validate
