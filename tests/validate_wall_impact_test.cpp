// A sphere on a plane wall at normal incidence through the engine (m_eff = m).
#include <gtest/gtest.h>

#include "validate/head_on_impact.hpp"
#include "validate/wall_impact.hpp"

namespace hf::validate {
namespace {

TEST(WallNormalImpact, EveryCaseWithinItsDerivedTolerance) {
  const auto cases = wall_impact_cases();
  ASSERT_EQ(cases.size(), kImpactDampingRatios.size());
  for (const auto& c : cases)
    for (const auto& r : c.run(Effort::Test))
      EXPECT_TRUE(r.pass) << r.case_name << " " << r.quantity << ": measured " << r.measured << " exact " << r.exact
                          << " rel_error " << r.rel_error << " > tolerance " << r.tolerance;
}

}  // namespace
}  // namespace hf::validate
