// The force-zero closed form of the damped linear contact (the reference of
// every normal-impact case) against an independent fine RK4 integration.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "validate/analytic/damped_impact.hpp"

namespace hf::validate {
namespace {

TEST(ForceZeroClosedForm, MatchesFineRk4OfTheOverlapOde) {
  // RK4 with 20000 steps per half period: its own error is (pi/2e4)^4 ~ 1e-17;
  // the force root and the peak are interpolated with errors O(h^2) ~ 2.5e-8
  // relative, so 1e-7 is the tolerance.
  for (double gamma : {0.0, 0.1, 0.2, 0.4, 0.6}) {
    for (double m : {0.5, 2.0}) {
      const ImpactPrediction exact = force_zero_impact(m, 1e5, gamma, 1.3);
      const ImpactPrediction rk4 = integrate_impact_rk4(m, 1e5, gamma, 1.3, 20000);
      EXPECT_NEAR(rk4.restitution / exact.restitution, 1, 1e-7) << "gamma " << gamma;
      EXPECT_NEAR(rk4.duration / exact.duration, 1, 1e-7) << "gamma " << gamma;
      EXPECT_NEAR(rk4.max_overlap / exact.max_overlap, 1, 1e-7) << "gamma " << gamma;
    }
  }
}

TEST(ForceZeroClosedForm, IsNotTheZeroOverlapFormula) {
  // Schwager & Poeschel's point: ending at zero force gives a higher e.
  EXPECT_NEAR(force_zero_impact(1, 1e5, 0.2, 1).restitution, 0.5717, 1e-4);
  EXPECT_NEAR(zero_overlap_restitution(0.2), 0.5266, 1e-4);
}

TEST(ForceZeroClosedForm, UndampedLimitIsHalfAPeriod) {
  const ImpactPrediction p = force_zero_impact(0.25, 4e4, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(p.restitution, 1.0);
  EXPECT_DOUBLE_EQ(p.duration, M_PI / 400.0);
  EXPECT_DOUBLE_EQ(p.max_overlap, 2.0 / 400.0);
}

TEST(ForceZeroClosedForm, RejectsDampingWhereItDoesNotHold) {
  EXPECT_THROW(force_zero_impact(1, 1, 0.75, 1), std::invalid_argument);
  EXPECT_THROW(force_zero_impact(1, 1, -0.1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hf::validate
