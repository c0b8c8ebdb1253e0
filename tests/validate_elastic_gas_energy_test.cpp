// An elastic frictionless gas in a box conserves energy (2e4 steps here,
// 1e5 in hopperflow validate; the 1e-4 bound holds a fortiori for the shorter
// run); without walls, total momentum is conserved to round-off.
#include <gtest/gtest.h>

#include "validate/elastic_gas.hpp"

namespace hf::validate {
namespace {

TEST(ElasticGas, EnergyAndMomentumWithinTolerance) {
  std::size_t rows = 0;
  for (const auto& c : elastic_gas_cases())
    for (const auto& r : c.run(Effort::Test)) {
      ++rows;
      EXPECT_TRUE(r.pass) << r.case_name << " " << r.quantity << ": measured " << r.measured << " exact " << r.exact
                          << " rel_error " << r.rel_error << " > tolerance " << r.tolerance;
    }
  ASSERT_GT(rows, 0u) << "no case ran";
}

}  // namespace
}  // namespace hf::validate
