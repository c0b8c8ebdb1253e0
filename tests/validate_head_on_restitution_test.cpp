// Two spheres head-on through the engine: restitution, contact duration,
// maximum overlap and momentum, equal (D = 1, 1) and unequal (D = 1, 2).
#include <gtest/gtest.h>

#include "validation_rows.hpp"

#include "validate/head_on_impact.hpp"

namespace hf::validate {
namespace {

TEST(HeadOnImpact, EveryCaseWithinItsDerivedTolerance) {
  const auto cases = head_on_cases();
  ASSERT_EQ(cases.size(), 2 * kImpactDampingRatios.size());
  expect_every_row_passes(cases);
}

}  // namespace
}  // namespace hf::validate
