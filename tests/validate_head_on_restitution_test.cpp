// Two spheres head-on through the engine: restitution, contact duration,
// maximum overlap and momentum, equal (D = 1, 1) and unequal (D = 1, 2).
#include <gtest/gtest.h>

#include "validate/head_on_impact.hpp"

namespace hf::validate {
namespace {

TEST(HeadOnImpact, EveryCaseWithinItsDerivedTolerance) {
  const auto cases = head_on_cases();
  ASSERT_EQ(cases.size(), 2 * kImpactDampingRatios.size());
  for (const auto& c : cases)
    for (const auto& r : c.run(Effort::Test))
      EXPECT_TRUE(r.pass) << r.case_name << " " << r.quantity << ": measured " << r.measured << " exact " << r.exact
                          << " rel_error " << r.rel_error << " > tolerance " << r.tolerance;
}

}  // namespace
}  // namespace hf::validate
