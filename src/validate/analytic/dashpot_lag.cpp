#include "validate/analytic/dashpot_lag.hpp"

#include <cmath>

namespace hf::validate {

ImpactPrediction dashpot_lag_prediction(double m_eff, double k, double gamma, double v0, double dt) {
  const double eps = gamma * std::sqrt(k / m_eff) * dt;
  return force_zero_impact(m_eff * (1 - eps), k, gamma / std::sqrt(1 - eps), v0);
}

double verlet_impact_tolerance(double exact, double lag, double omega0_dt) {
  return std::abs(lag / exact - 1) + 0.25 * omega0_dt * omega0_dt;
}

}  // namespace hf::validate
