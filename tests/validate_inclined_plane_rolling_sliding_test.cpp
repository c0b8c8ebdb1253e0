// Contact-law validation through the engine: the inclined plane cases of
// hopperflow validate (src/validate/inclined_plane.cpp), each quantity within its derived tolerance.
#include <gtest/gtest.h>

#include "validation_rows.hpp"

#include "validate/inclined_plane.hpp"

namespace hf::validate {
namespace {

TEST(InclinedPlane, EveryCaseWithinItsDerivedTolerance) {
  expect_every_row_passes(inclined_plane_cases());
}

}  // namespace
}  // namespace hf::validate
