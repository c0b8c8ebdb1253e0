// Contact-law validation through the engine: the inclined plane cases of
// hopperflow validate (src/validate/inclined_plane.cpp), each quantity within its derived tolerance.
#include <gtest/gtest.h>

#include "validate/inclined_plane.hpp"

namespace hf::validate {
namespace {

TEST(InclinedPlane, EveryCaseWithinItsDerivedTolerance) {
  const auto cases = inclined_plane_cases();
  ASSERT_FALSE(cases.empty());
  for (const auto& c : cases)
    for (const auto& r : c.run(Effort::Test))
      EXPECT_TRUE(r.pass) << r.case_name << " " << r.quantity << ": measured " << r.measured << " exact " << r.exact
                          << " rel_error " << r.rel_error << " > tolerance " << r.tolerance;
}

}  // namespace
}  // namespace hf::validate
