#pragma once
// What sets the period: T = c * k_n^a * H^b, fitted by linear least squares on
//   log T = log c + a log k_n + b log H
// over the study's stiffness series (k_n varied, H fixed) and height series (H varied, k_n
// fixed), each point's T its period_velocity. Only periodic points carry a period; the others
// are kept aside with the reason, so that a refusal can say which points were unusable and why.
//
// Uncertainty: with n points and n - 3 degrees of freedom, the residual variance
// s^2 = RSS / (n - 3) and cov(log c, a, b) = s^2 (X^T X)^-1 (X the n x 3 design [1, log k_n,
// log H]); se(c) = c * se(log c), the delta method, since c = exp(log c). With n = 3 the line
// passes through every point: s^2, and with it every standard error, is undefined (NaN here),
// not zero.
#include <string>
#include <vector>

namespace hf::analysis {

struct PeriodPoint {
  std::string label;      // names the point in messages, e.g. "stiffness contact.kn=1e5"
  double kn = 0;          // contact.kn of its run (NaN: not in its config)
  double height = 0;      // hopper.height of its run (NaN: not in its config)
  double period = 0;      // period_velocity of its analysis (NaN: none found)
  std::string status;     // period_velocity_status; the point is periodic when it is "periodic"
  std::string same_run_as;  // label of an earlier point with the same run config (the reference is
                            // in both series): one measurement, so it enters the fit once
};

struct UnusablePoint {
  std::string label;
  std::string why;
};

struct PeriodPowerLaw {
  bool fitted = false;
  std::string refusal;                 // why there is no fit (empty when fitted)
  std::vector<PeriodPoint> used;       // the points in the fit, in input order
  std::vector<UnusablePoint> unusable; // the others, each with its reason
  double a = 0, b = 0, c = 0, log_c = 0;
  int degrees_of_freedom = 0;          // used.size() - 3
  // NaN when degrees_of_freedom == 0 (undefined, see above).
  double residual_variance = 0, se_a = 0, se_b = 0, se_log_c = 0, se_c = 0;
  bool uncertainty_defined() const { return fitted && degrees_of_freedom > 0; }
};

// Refuses (fitted = false, refusal says why) with fewer than 3 usable points, or when the usable
// points do not determine a and b apart (every k_n equal, every H equal, or log k_n and log H
// collinear).
PeriodPowerLaw fit_period_power_law(const std::vector<PeriodPoint>& points);

}  // namespace hf::analysis
