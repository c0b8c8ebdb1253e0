#include "validate/analytic/oblique_impact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hf::validate {

ObliqueImpactOutcome sliding_impact(const ObliqueImpactInput& in, double e) {
  const double jn_per_m = (1 + e) * in.vn;
  return {e, 1 - in.friction * jn_per_m / in.vt, 2.5 * in.friction * jn_per_m / in.vt, 0, 0};
}

bool slides_throughout(const ObliqueImpactInput& in, double e) {
  return in.damping_ratio == 0 && in.kt * in.vt >= in.friction * in.kn * in.vn &&
         in.vt >= 3.5 * in.friction * (1 + e) * in.vn;
}

ObliqueImpactOutcome sticking_impact(const ObliqueImpactInput& in, double e, double duration) {
  const double wt = std::sqrt(3.5 * in.kt / in.mass);
  const double a = 1 - std::cos(wt * duration);
  return {e, 1 - a / 3.5, 2.5 * a / 3.5, duration, in.kt * std::abs(in.vt / wt * std::sin(wt * duration))};
}

namespace {
struct State {
  double d, dd, u, w, xi;  // overlap, its rate, centre tangential speed, R w_y, spring
};
State axpy(const State& s, double h, const State& k) {
  return {s.d + h * k.d, s.dd + h * k.dd, s.u + h * k.u, s.w + h * k.w, s.xi + h * k.xi};
}
}  // namespace

ObliqueImpactOutcome integrate_oblique_impact(const ObliqueImpactInput& in, int steps) {
  const double m = in.mass, c = 2 * in.damping_ratio * std::sqrt(m * in.kn);
  const double h = std::numbers::pi / std::sqrt(in.kn / m) / steps;
  auto normal_force = [&](const State& s) { return std::max(0.0, in.kn * s.d + c * s.dd); };
  // frozen_cap < 0: the cap of the state itself; >= 0: that value (see the end below).
  auto tangential_force = [&](const State& s, double frozen_cap = -1) {
    const double cap = frozen_cap >= 0 ? frozen_cap : in.friction * normal_force(s);
    return std::clamp(-in.kt * s.xi, -cap, cap);
  };
  auto rhs = [&](const State& s, double frozen_cap) {
    const double ft = tangential_force(s, frozen_cap);
    return State{s.dd, -normal_force(s) / m, ft / m, -2.5 * ft / m, s.u - s.w};
  };
  auto rk4 = [&](const State& y, double step, double frozen_cap) {
    const State k1 = rhs(y, frozen_cap), k2 = rhs(axpy(y, 0.5 * step, k1), frozen_cap),
                k3 = rhs(axpy(y, 0.5 * step, k2), frozen_cap), k4 = rhs(axpy(y, step, k3), frozen_cap);
    State next{y.d + step / 6 * (k1.d + 2 * k2.d + 2 * k3.d + k4.d),
               y.dd + step / 6 * (k1.dd + 2 * k2.dd + 2 * k3.dd + k4.dd),
               y.u + step / 6 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u),
               y.w + step / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w),
               y.xi + step / 6 * (k1.xi + 2 * k2.xi + 2 * k3.xi + k4.xi)};
    const double cap = in.friction * normal_force(next) / in.kt;
    next.xi = std::clamp(next.xi, -cap, cap);
    return next;
  };
  State s{0, in.vn, in.vt, 0, 0};
  double t = 0;
  for (long n = 0; n < 100L * steps; ++n) {
    const State next = rk4(s, h, -1);
    const double f0 = in.kn * s.d + c * s.dd, f1 = in.kn * next.d + c * next.dd;
    if (f1 <= 0) {
      // The end lies in this step. With a large mu the spring force drops to 0
      // there (a jump), so interpolating the step would be O(h); instead step
      // again from s by the fraction a of h up to the (linearly interpolated)
      // force zero, with the cap frozen at its value at s: the stage at the end
      // point would otherwise see F_n = 0 and drop the spring one stage early.
      // A frozen cap errs by O(h) over a time h only while sliding: O(h^2).
      const double a = f0 / (f0 - f1);
      const State end = rk4(s, a * h, in.friction * normal_force(s));
      return {-end.dd / in.vn, end.u / in.vt, end.w / in.vt, t + a * h, std::abs(tangential_force(s))};
    }
    s = next;
    t += h;
  }
  throw std::runtime_error("integrate_oblique_impact: the normal force never vanished");
}

}  // namespace hf::validate
