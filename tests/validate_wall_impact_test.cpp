// A sphere on a plane wall at normal incidence through the engine (m_eff = m).
#include <gtest/gtest.h>

#include "validation_rows.hpp"

#include "validate/head_on_impact.hpp"
#include "validate/wall_impact.hpp"

namespace hf::validate {
namespace {

TEST(WallNormalImpact, EveryCaseWithinItsDerivedTolerance) {
  const auto cases = wall_impact_cases();
  ASSERT_EQ(cases.size(), kImpactDampingRatios.size());
  expect_every_row_passes(cases);
}

}  // namespace
}  // namespace hf::validate
