// The period's power law T = c k_n^a H^b (analysis/src/period_power_law.hpp): exact recovery from
// noise-free periods, standard errors against their closed form on a 2 x 2 factorial design, and
// the refusals (too few usable points, a rank-deficient design) that name what was unusable.
#include <gtest/gtest.h>

#include <cmath>

#include "period_power_law.hpp"

namespace {
using namespace hf::analysis;

PeriodPoint periodic(const std::string& label, double kn, double h, double t) { return {label, kn, h, t, "periodic"}; }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(PeriodPowerLaw, RecoversTheExponentsAndPrefactorOfNoiseFreePeriodsOfTheStudysTwoSeries) {
  // The study's design: the stiffness series at H = 64, the height series at k_n = 1e5.
  const double a = -0.5, b = 0.75, c = 3.2;
  std::vector<PeriodPoint> pts;
  for (double kn : {2.5e4, 1e5, 4e5, 1.6e6}) pts.push_back(periodic("kn", kn, 64, c * std::pow(kn, a) * std::pow(64, b)));
  for (double h : {40, 48, 56, 64, 80}) pts.push_back(periodic("H", 1e5, h, c * std::pow(1e5, a) * std::pow(h, b)));
  const PeriodPowerLaw f = fit_period_power_law(pts);
  ASSERT_TRUE(f.fitted) << f.refusal;
  // Exact up to rounding: log T is built from pow and undone by log, QR then solves a 9 x 3 system.
  EXPECT_NEAR(f.a, a, 1e-12);
  EXPECT_NEAR(f.b, b, 1e-12);
  EXPECT_NEAR(f.c / c, 1, 1e-11);
  EXPECT_EQ(f.used.size(), 9u);
  EXPECT_EQ(f.degrees_of_freedom, 6);
  EXPECT_LT(f.residual_variance, 1e-25);
  EXPECT_TRUE(f.uncertainty_defined());
}

TEST(PeriodPowerLaw, StandardErrorsMatchTheClosedFormOfATwoByTwoFactorialDesign) {
  // log k_n, log H in {-1, +1}: X^T X = 4 I, so each estimate is a contrast of y / 4, the one
  // residual degree of freedom is the interaction contrast d = sum(x1 x2 y) / 4 (every residual
  // is +-d), s^2 = 4 d^2 / 1 and every standard error is sqrt(s^2 / 4) = |d|.
  const double e = std::exp(1.0);
  const double y[4] = {0.3, -0.1, 0.55, 0.02};  // log T at (x1, x2) = (-,-), (-,+), (+,-), (+,+)
  const double x1[4] = {-1, -1, 1, 1}, x2[4] = {-1, 1, -1, 1};
  std::vector<PeriodPoint> pts;
  for (int i = 0; i < 4; ++i) pts.push_back(periodic("p", std::pow(e, x1[i]), std::pow(e, x2[i]), std::exp(y[i])));
  double mean = 0, ca = 0, cb = 0, d = 0;
  for (int i = 0; i < 4; ++i) {
    mean += y[i] / 4;
    ca += x1[i] * y[i] / 4;
    cb += x2[i] * y[i] / 4;
    d += x1[i] * x2[i] * y[i] / 4;
  }
  const PeriodPowerLaw f = fit_period_power_law(pts);
  ASSERT_TRUE(f.fitted) << f.refusal;
  EXPECT_EQ(f.degrees_of_freedom, 1);
  // Tolerance 1e-12: the design's logs are +-1 only up to rounding of exp and log.
  EXPECT_NEAR(f.log_c, mean, 1e-12);
  EXPECT_NEAR(f.a, ca, 1e-12);
  EXPECT_NEAR(f.b, cb, 1e-12);
  EXPECT_NEAR(f.residual_variance, 4 * d * d, 1e-12);
  EXPECT_NEAR(f.se_a, std::abs(d), 1e-12);
  EXPECT_NEAR(f.se_b, std::abs(d), 1e-12);
  EXPECT_NEAR(f.se_log_c, std::abs(d), 1e-12);
  EXPECT_NEAR(f.se_c, std::exp(mean) * std::abs(d), 1e-12);  // delta method
}

TEST(PeriodPowerLaw, ThreePointsFitExactlyWithTheUncertaintyUndefinedNotZero) {
  const PeriodPowerLaw f =
      fit_period_power_law({periodic("a", 1e5, 64, 0.6), periodic("b", 4e5, 64, 0.31), periodic("c", 1e5, 40, 0.45)});
  ASSERT_TRUE(f.fitted) << f.refusal;
  EXPECT_EQ(f.degrees_of_freedom, 0);
  EXPECT_FALSE(f.uncertainty_defined());
  for (double v : {f.residual_variance, f.se_a, f.se_b, f.se_c, f.se_log_c}) EXPECT_TRUE(std::isnan(v)) << v;
  EXPECT_NEAR(f.a, std::log(0.31 / 0.6) / std::log(4.0), 1e-12);
  EXPECT_NEAR(f.b, std::log(0.45 / 0.6) / std::log(40.0 / 64), 1e-12);
}

TEST(PeriodPowerLaw, FewerThanThreeUsablePointsIsRefusedNamingEachUnusablePointAndWhy) {
  const PeriodPowerLaw f = fit_period_power_law({periodic("stiffness contact.kn=1e5", 1e5, 64, 0.6),
                                                 {"stiffness contact.kn=4e5", 4e5, 64, NAN, "not_significant"},
                                                 periodic("height hopper.height=40", 1e5, 40, -1),
                                                 periodic("height hopper.height=48", NAN, 48, 0.5)});
  EXPECT_FALSE(f.fitted);
  EXPECT_TRUE(f.used.empty());
  ASSERT_EQ(f.unusable.size(), 3u);
  EXPECT_TRUE(has(f.refusal, "1 usable point, at least 3 needed")) << f.refusal;
  EXPECT_TRUE(has(f.refusal, "stiffness contact.kn=4e5 (aperiodic (period_velocity_status = not_significant))"))
      << f.refusal;
  EXPECT_TRUE(has(f.refusal, "height hopper.height=40 (period_velocity = -1 is not a positive number)")) << f.refusal;
  EXPECT_TRUE(has(f.refusal, "height hopper.height=48 (contact.kn = nan is not a positive number)")) << f.refusal;
}

TEST(PeriodPowerLaw, ADesignThatCannotSeparateTheExponentsIsRefusedSayingWhich) {
  // Only the stiffness series periodic: H = 64 throughout, b undetermined.
  const PeriodPowerLaw same_h = fit_period_power_law(
      {periodic("k1", 2.5e4, 64, 1.2), periodic("k2", 1e5, 64, 0.6), periodic("k3", 4e5, 64, 0.3),
       {"h40", 1e5, 40, NAN, "below_threshold"}});
  EXPECT_FALSE(same_h.fitted);
  EXPECT_TRUE(has(same_h.refusal, "rank-deficient design: every usable point has H = 64, so b is not determined")) << same_h.refusal;
  EXPECT_TRUE(has(same_h.refusal, "h40 (aperiodic")) << same_h.refusal;
  const PeriodPowerLaw same_k = fit_period_power_law(
      {periodic("h1", 1e5, 40, 0.4), periodic("h2", 1e5, 56, 0.5), periodic("h3", 1e5, 80, 0.6)});
  EXPECT_TRUE(has(same_k.refusal, "every usable point has k_n = 100000, so a is not determined")) << same_k.refusal;
  // k_n = H^2 at every point: log k_n = 2 log H.
  const PeriodPowerLaw together = fit_period_power_law(
      {periodic("t1", 1600, 40, 0.4), periodic("t2", 3136, 56, 0.5), periodic("t3", 6400, 80, 0.6)});
  EXPECT_TRUE(has(together.refusal, "log k_n and log H of the usable points are collinear")) << together.refusal;
}
