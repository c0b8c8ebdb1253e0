#include "validate/analytic/damped_impact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace hf::validate {

ImpactPrediction force_zero_impact(double m_eff, double k, double gamma, double v0) {
  if (!(gamma >= 0 && gamma < std::numbers::sqrt2 / 2)) {
    std::ostringstream os;
    os << "damping_ratio = " << gamma << ": the force-zero closed form needs 0 <= damping_ratio < 1/sqrt(2)";
    throw std::invalid_argument(os.str());
  }
  const double w0 = std::sqrt(k / m_eff);
  const double s = std::sqrt(1 - gamma * gamma);
  const double phase_end = std::numbers::pi - 2 * std::asin(gamma);
  return {std::exp(-gamma * phase_end / s), phase_end / (w0 * s),
          v0 / w0 * std::exp(-gamma * std::acos(gamma) / s)};
}

double zero_overlap_restitution(double gamma) {
  return std::exp(-std::numbers::pi * gamma / std::sqrt(1 - gamma * gamma));
}

ImpactPrediction integrate_impact_rk4(double m, double k, double gamma, double v0, int steps) {
  const double c = 2 * gamma * std::sqrt(m * k);
  const double h = std::numbers::pi / std::sqrt(k / m) / steps;
  auto accel = [&](double x, double v) { return -(k * x + c * v) / m; };
  auto force = [&](double x, double v) { return k * x + c * v; };
  double x = 0, v = v0, t = 0, x_max = 0;
  // The dashpot makes the force jump to c v0 > 0 at entry, so the first sign
  // change of the force after t = 0 is the end (it is positive before).
  for (long n = 0; n < 100L * steps; ++n) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double f0 = force(x, v), f1 = force(xn, vn);
    if (v > 0 && vn <= 0) {
      // Peak inside this step: the cubic Hermite interpolant of x has its extremum
      // close to where the linear interpolant of v vanishes (error O(h^3) in x).
      const double s = v / (v - vn);
      const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
      const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
      x_max = std::max(x_max, h00 * x + h10 * h * v + h01 * xn + h11 * h * vn);
    }
    if (f1 <= 0) {
      const double s = f0 / (f0 - f1);
      return {-(v + s * (vn - v)) / v0, t + s * h, x_max};
    }
    x = xn;
    v = vn;
    t += h;
  }
  throw std::runtime_error("integrate_impact_rk4: the force never vanished");
}

}  // namespace hf::validate
