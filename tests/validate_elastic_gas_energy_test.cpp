// An elastic frictionless gas in a box conserves energy (2e4 steps here,
// 1e5 in hopperflow validate; the 1e-4 bound holds a fortiori for the shorter
// run); without walls, total momentum is conserved to round-off.
#include <gtest/gtest.h>

#include "validation_rows.hpp"

#include "validate/elastic_gas.hpp"

namespace hf::validate {
namespace {

TEST(ElasticGas, EnergyAndMomentumWithinTolerance) {
  expect_every_row_passes(elastic_gas_cases());
}

}  // namespace
}  // namespace hf::validate
