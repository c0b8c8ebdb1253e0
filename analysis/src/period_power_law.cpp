#include "period_power_law.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>

namespace hf::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// "" when the point can enter the fit, else why not.
std::string why_unusable(const PeriodPoint& p) {
  if (!p.same_run_as.empty()) return "the same run config as " + p.same_run_as + ", counted once";
  if (p.status != "periodic") return "aperiodic (period_velocity_status = " + (p.status.empty() ? "missing" : p.status) + ")";
  if (!(std::isfinite(p.period) && p.period > 0)) return "period_velocity = " + text(p.period) + " is not a positive number";
  if (!(std::isfinite(p.kn) && p.kn > 0)) return "contact.kn = " + text(p.kn) + " is not a positive number";
  if (!(std::isfinite(p.height) && p.height > 0)) return "hopper.height = " + text(p.height) + " is not a positive number";
  return "";
}

bool all_equal(const std::vector<PeriodPoint>& ps, double PeriodPoint::*field) {
  for (const auto& p : ps)
    if (p.*field != ps.front().*field) return false;
  return true;
}

std::string unusable_list(const std::vector<UnusablePoint>& u) {
  if (u.empty()) return "";
  std::string s = "; unusable:";
  for (const auto& p : u) s += " " + p.label + " (" + p.why + ");";
  s.pop_back();
  return s;
}

}  // namespace

PeriodPowerLaw fit_period_power_law(const std::vector<PeriodPoint>& points) {
  PeriodPowerLaw f;
  for (const auto& p : points) {
    const std::string why = why_unusable(p);
    if (why.empty())
      f.used.push_back(p);
    else
      f.unusable.push_back({p.label, why});
  }
  const auto n = static_cast<Eigen::Index>(f.used.size());
  if (n < 3) {
    f.refusal = std::to_string(n) + " usable point" + (n == 1 ? "" : "s") + ", at least 3 needed for c, a and b" +
                unusable_list(f.unusable);
    f.used.clear();
    return f;
  }
  Eigen::MatrixXd X(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const PeriodPoint& p = f.used[static_cast<std::size_t>(i)];
    X.row(i) << 1.0, std::log(p.kn), std::log(p.height);
    y(i) = std::log(p.period);
  }
  // Rank: the singular values of X with its columns scaled to unit length (log k_n ~ 12 and
  // log H ~ 4 would otherwise weigh the test); exact collinearity leaves one at rounding level.
  const Eigen::VectorXd norms = X.colwise().norm();
  const Eigen::MatrixXd Xs = X * norms.cwiseInverse().asDiagonal();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(Xs).singularValues();
  if (sv(2) <= 1e-9 * sv(0)) {
    const bool same_kn = all_equal(f.used, &PeriodPoint::kn), same_h = all_equal(f.used, &PeriodPoint::height);
    f.refusal = std::string("rank-deficient design: ") +
                (same_kn ? "every usable point has k_n = " + text(f.used.front().kn) + ", so a is not determined"
                 : same_h ? "every usable point has H = " + text(f.used.front().height) + ", so b is not determined"
                          : "log k_n and log H of the usable points are collinear, so a and b cannot be told apart") +
                unusable_list(f.unusable);
    f.used.clear();
    return f;
  }
  const Eigen::Vector3d beta = X.colPivHouseholderQr().solve(y);
  const Eigen::Matrix3d inv = (X.transpose() * X).inverse();
  f.fitted = true;
  f.log_c = beta(0);
  f.a = beta(1);
  f.b = beta(2);
  f.c = std::exp(f.log_c);
  f.degrees_of_freedom = static_cast<int>(n) - 3;
  if (f.degrees_of_freedom == 0) {
    f.residual_variance = f.se_a = f.se_b = f.se_log_c = f.se_c = kNaN;
    return f;
  }
  f.residual_variance = (y - X * beta).squaredNorm() / f.degrees_of_freedom;
  f.se_log_c = std::sqrt(f.residual_variance * inv(0, 0));
  f.se_a = std::sqrt(f.residual_variance * inv(1, 1));
  f.se_b = std::sqrt(f.residual_variance * inv(2, 2));
  f.se_c = f.c * f.se_log_c;
  return f;
}

}  // namespace hf::analysis
