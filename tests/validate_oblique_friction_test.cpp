// Contact-law validation through the engine: the oblique impact cases of
// hopperflow validate (src/validate/oblique_impact.cpp), each quantity within its derived tolerance.
#include <gtest/gtest.h>

#include "validation_rows.hpp"

#include <cmath>

#include "validate/oblique_impact.hpp"

namespace hf::validate {
namespace {

TEST(ObliqueImpact, EveryCaseWithinItsDerivedTolerance) {
  expect_every_row_passes(oblique_impact_cases());
}

}  // namespace
}  // namespace hf::validate

#include "validate/analytic/damped_impact.hpp"
#include "validate/analytic/oblique_impact.hpp"

namespace hf::validate {
namespace {

// The RK4 reference of the oblique cases reproduces both closed forms where they hold.
TEST(ObliqueReference, MatchesGrossSlidingClosedForm) {
  const ObliqueImpactInput in{M_PI / 6, 0.5, 1e5, 1e5, 0.0, 0.3, 1.0, 5.0};
  ASSERT_TRUE(slides_throughout(in, 1.0));
  const ObliqueImpactOutcome ref = integrate_oblique_impact(in, 20000), cf = sliding_impact(in, 1.0);
  EXPECT_NEAR(ref.normal_restitution, 1.0, 1e-7);
  EXPECT_NEAR(ref.tangential_ratio, cf.tangential_ratio, 1e-7);
  EXPECT_NEAR(ref.spin_ratio, cf.spin_ratio, 1e-7);
}

// gamma = 0.2; in this mu -> infinity limit the spring force jumps to 0 at the
// end, which the reference's last partial step must handle (see its comment).
TEST(ObliqueReference, MatchesStickingLimitClosedForm) {
  for (double kt : {1e5, 1e5 * 2 / 7}) {
    const ObliqueImpactInput in{M_PI / 6, 0.5, 1e5, kt, 0.2, 1e9, 1.0, 1.0};
    const ImpactPrediction n = force_zero_impact(in.mass, in.kn, in.damping_ratio, in.vn);
    const ObliqueImpactOutcome ref = integrate_oblique_impact(in, 20000),
                               cf = sticking_impact(in, n.restitution, n.duration);
    // Linear interpolation at the end: O(h^2) ~ (pi/2e4)^2 of the spring's swing.
    EXPECT_NEAR(ref.tangential_ratio, cf.tangential_ratio, 1e-6) << "kt " << kt;
    EXPECT_NEAR(ref.spin_ratio, cf.spin_ratio, 1e-6) << "kt " << kt;
  }
}

// kt = (2/7) kn, gamma = 0: the tangential period equals the normal one, the
// slip is exactly reversed.
TEST(ObliqueReference, EqualPeriodsReverseTheSlip) {
  const ObliqueImpactInput in{M_PI / 6, 0.5, 1e5, 1e5 * 2 / 7, 0.0, 1e9, 1.0, 1.0};
  const ObliqueImpactOutcome cf = sticking_impact(in, 1.0, M_PI / std::sqrt(in.kn / in.mass));
  EXPECT_NEAR(cf.tangential_ratio - cf.spin_ratio, -1.0, 1e-12);
}

}  // namespace
}  // namespace hf::validate
