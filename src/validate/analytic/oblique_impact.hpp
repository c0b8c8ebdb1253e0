#pragma once

namespace hf::validate {

// A sphere (mass m, radius R, I = 2/5 m R^2, not spinning) hits a plane with
// normal speed vn and tangential centre speed vt > 0 (along x, normal z).
// The law: F_n = max(0, kn d + c d'), a tangential spring xi (xi' = slip
// s = vt - R w_y) with F_t = -kt xi capped at |F_t| <= mu F_n (xi cut back to
// the cap). Then m vt' = F_t and (R w_y)' = -R^2 F_t / I = -(5/2) F_t / m, so
// s' = (7/2) F_t / m: while sticking the spring oscillates at
// omega_t = sqrt(7 kt / (2 m)) (Schaefer, Dippel & Wolf 1996; Di Renzo & Di Maio 2004).
struct ObliqueImpactInput {
  double mass, radius, kn, kt, damping_ratio, friction, vn, vt;
};

// Outcome, velocities in units of the incoming tangential speed vt.
struct ObliqueImpactOutcome {
  double normal_restitution;  // -vn'/vn
  double tangential_ratio;    // vt'/vt (centre)
  double spin_ratio;          // R w_y' / vt (R w_y = vt' means rolling)
  double duration;            // time with F_n > 0
  double end_spring_force;    // |F_t| just before the end (what a step boundary cuts)
};

// Gross sliding (impulse balance, Maw, Barber & Fawcett 1976 for the rigid
// limit): J_t = -mu J_n with J_n = m (1 + e) vn, so
//   vt' = vt - mu (1 + e) vn,   R w_y' = (5/2) mu (1 + e) vn.
// Exact for the law when the spring is at its cap throughout: gamma = 0 (no
// force jump at the touch), kt vt >= mu kn vn (the spring outruns the cap at
// the start) and vt >= (7/2) mu (1 + e) vn (the slip never stops).
ObliqueImpactOutcome sliding_impact(const ObliqueImpactInput& in, double restitution);
bool slides_throughout(const ObliqueImpactInput& in, double restitution);

// Sticking limit (mu -> infinity): xi = (vt/omega_t) sin(omega_t t) up to the
// end t* of the normal contact, so with a = 1 - cos(omega_t t*)
//   vt' / vt = 1 - (2/7) a,   R w_y' / vt = (5/7) a,   s'/s = cos(omega_t t*).
ObliqueImpactOutcome sticking_impact(const ObliqueImpactInput& in, double restitution, double duration);

// The reference where neither closed form holds: the five ODEs above
// integrated by RK4 with `steps` steps per undamped normal half period; the
// force is capped in every stage and xi projected onto the cap after each
// step; the end is the interpolated zero of the normal force. Shares no code
// with the engine's law.
ObliqueImpactOutcome integrate_oblique_impact(const ObliqueImpactInput& in, int steps);

}  // namespace hf::validate
