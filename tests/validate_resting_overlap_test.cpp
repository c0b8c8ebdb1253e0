// Contact-law validation through the engine: the resting contact cases of
// hopperflow validate (src/validate/resting_contact.cpp), each quantity within its derived tolerance.
#include <gtest/gtest.h>

#include "validate/resting_contact.hpp"

namespace hf::validate {
namespace {

TEST(RestingContact, EveryCaseWithinItsDerivedTolerance) {
  const auto cases = resting_contact_cases();
  ASSERT_FALSE(cases.empty());
  for (const auto& c : cases)
    for (const auto& r : c.run(Effort::Test))
      EXPECT_TRUE(r.pass) << r.case_name << " " << r.quantity << ": measured " << r.measured << " exact " << r.exact
                          << " rel_error " << r.rel_error << " > tolerance " << r.tolerance;
}

}  // namespace
}  // namespace hf::validate
