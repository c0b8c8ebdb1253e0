// Contact-law validation through the engine: the resting contact cases of
// hopperflow validate (src/validate/resting_contact.cpp), each quantity within its derived tolerance.
#include <gtest/gtest.h>

#include "validation_rows.hpp"

#include "validate/resting_contact.hpp"

namespace hf::validate {
namespace {

TEST(RestingContact, EveryCaseWithinItsDerivedTolerance) {
  expect_every_row_passes(resting_contact_cases());
}

}  // namespace
}  // namespace hf::validate
