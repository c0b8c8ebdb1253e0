#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/lanes.hpp"
#include "core/vec3.hpp"

namespace hf {

// The study's "standard model": linear normal spring with a viscous dashpot
// (no attraction) and a linear tangential spring capped by Coulomb friction.
struct ContactLaw {
  double kn = 1e5;             // normal stiffness (force / length)
  double kt = 1e5;             // tangential stiffness (force / length)
  double damping_ratio = 0.2;  // normal dashpot as a fraction of critical damping
  double friction = 0.4;       // Coulomb coefficient mu

  // c_n = 2 gamma sqrt(m_eff k_n): gamma of critical for the contact's own oscillator.
  double dashpot(double m_eff) const { return 2.0 * damping_ratio * std::sqrt(m_eff * kn); }
};

// Geometry and kinematics of one touching contact, seen from grain i.
//   n       unit normal along the repulsive force on i (from j, or from the wall, towards i)
//   overlap delta > 0
//   v_rel   velocity of i's surface relative to j's surface at the contact point
struct ContactKinematics {
  Vec3 n;
  double overlap;
  Vec3 v_rel;
  double m_eff;
};

struct ContactForce {
  Vec3 force;        // on i (the partner gets -force)
  Vec3 tangential;   // its tangential part (what exerts torque)
};

template <class T>
struct ContactForceLanes {
  lanes::V3<T> force, tangential;
};

template <class T>
[[gnu::always_inline]] inline T splat(double v) {
  return T{} + v;
}

// Projects the spring onto the plane normal to n, keeping its length.
// With e = (s.n)^2 / |s|^2 the length factor is 1 / sqrt(1 - e); a contact
// frame turns by ~|v| dt / d per step (1e-5 rad in the reference), so e is ~1e-10 and the series
// 1 + e/2 + 3e^2/8 (error 5e^3/16 < 4e-17 below e = 5e-6) saves a square root,
// a division and a second norm on the hot path without changing the result beyond round-off.
// A zero spring (a new contact) gives e = 0 through the floor on |s|^2.
template <class T>
[[gnu::always_inline]] inline void rotate_into_tangent_plane(lanes::V3<T>& shear, const lanes::V3<T>& n) {
  const T s2 = dot(shear, shear);
  const T sn = dot(shear, n);
  shear = shear - sn * n;
  const T e = sn * sn / lanes::max(s2, splat<T>(std::numeric_limits<double>::min()));
  T factor = 1.0 + e * (0.5 + 0.375 * e);
  if (lanes::any(e >= 5e-6)) [[unlikely]]
    factor = lanes::select(e < 5e-6, factor, lanes::select(e < 1.0, 1.0 / lanes::sqrt(1.0 - e), splat<T>(1.0)));
  shear = factor * shear;
}

// One evaluation of the law; `shear` is the contact's tangential spring
// elongation (its history), updated in place.
//
// The spring is first rotated into the current tangent plane, keeping its
// length (the contact frame turns with the grains; dropping the normal part
// without rescaling would leak stored energy), then advanced by the tangential
// slip of this step. When kt|shear| exceeds mu F_n the spring is cut back to
// the Coulomb cap, so that sliding stores no more than the cap and a reversal
// of slip un-sticks at once. The cap scale is exactly 1 for a sticking contact.
// `dashpot` is law.dashpot(m_eff), which the pair loop precomputes per pair at rebuilds.
//
// One template for a double and for Lanes4 (see lanes.hpp), without
// data-dependent branches: the clamp and the cap are max and min.
template <class T>
[[gnu::always_inline]] inline ContactForceLanes<T> contact_law(const ContactLaw& law, const lanes::V3<T>& n,
                                                               T overlap, const lanes::V3<T>& v_rel, T dashpot,
                                                               double dt, lanes::V3<T>& shear) {
  const T vn = dot(v_rel, n);  // > 0: separating
  const T fn = lanes::max(splat<T>(0.0), law.kn * overlap - dashpot * vn);

  rotate_into_tangent_plane(shear, n);
  shear = shear + splat<T>(dt) * (v_rel - vn * n);

  const T ft2 = (law.kt * law.kt) * dot(shear, shear);
  const T cap_scale = lanes::min(
      splat<T>(1.0), law.friction * fn / lanes::sqrt(lanes::max(ft2, splat<T>(std::numeric_limits<double>::min()))));
  shear = cap_scale * shear;
  const lanes::V3<T> ft = splat<T>(-law.kt) * shear;
  return {fn * n + ft, ft};
}

[[gnu::always_inline]] inline lanes::V3<double> to_lanes(const Vec3& a) { return {a.x(), a.y(), a.z()}; }
[[gnu::always_inline]] inline Vec3 from_lanes(const lanes::V3<double>& a) { return {a.x, a.y, a.z}; }

inline ContactForce evaluate_contact(const ContactLaw& law, const Vec3& n, double overlap, const Vec3& v_rel,
                                     double dashpot, double dt, Vec3& shear) {
  lanes::V3<double> s = to_lanes(shear);
  const auto f = contact_law<double>(law, to_lanes(n), overlap, to_lanes(v_rel), dashpot, dt, s);
  shear = from_lanes(s);
  return {from_lanes(f.force), from_lanes(f.tangential)};
}

inline ContactForce evaluate_contact(const ContactLaw& law, const ContactKinematics& c, double dt,
                                     Vec3& shear) {
  return evaluate_contact(law, c.n, c.overlap, c.v_rel, law.dashpot(c.m_eff), dt, shear);
}

// Relative surface velocity at the contact of i (radius a_i) and j (radius a_j),
// n pointing from j to i: the contact point is at -a_i n from i and +a_j n from j.
template <class T>
[[gnu::always_inline]] inline lanes::V3<T> contact_relative_velocity(const lanes::V3<T>& vi, const lanes::V3<T>& wi,
                                                                     T ai, const lanes::V3<T>& vj,
                                                                     const lanes::V3<T>& wj, T aj,
                                                                     const lanes::V3<T>& n) {
  return (vi - vj) - cross(ai * wi + aj * wj, n);
}

inline Vec3 contact_relative_velocity(const Vec3& vi, const Vec3& wi, double ai, const Vec3& vj,
                                      const Vec3& wj, double aj, const Vec3& n) {
  return from_lanes(
      contact_relative_velocity<double>(to_lanes(vi), to_lanes(wi), ai, to_lanes(vj), to_lanes(wj), aj, to_lanes(n)));
}

}  // namespace hf
