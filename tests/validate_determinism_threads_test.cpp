// The same frictional packing gives a bitwise identical state after 3000
// steps with 1 and 2 OpenMP threads.
#include <gtest/gtest.h>

#include "validation_rows.hpp"

#include "validate/elastic_gas.hpp"

namespace hf::validate {
namespace {

TEST(Determinism, OneAndTwoThreadsBitwiseIdentical) {
  expect_every_row_passes(determinism_cases());
}

}  // namespace
}  // namespace hf::validate
