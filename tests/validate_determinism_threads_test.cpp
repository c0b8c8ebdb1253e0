// The same frictional packing gives a bitwise identical state after 3000
// steps with 1 and 2 OpenMP threads.
#include <gtest/gtest.h>

#include "validate/elastic_gas.hpp"

namespace hf::validate {
namespace {

TEST(Determinism, OneAndTwoThreadsBitwiseIdentical) {
  std::size_t rows = 0;
  for (const auto& c : determinism_cases())
    for (const auto& r : c.run(Effort::Test)) {
      ++rows;
      EXPECT_TRUE(r.pass) << r.case_name << " " << r.quantity << ": " << r.measured << " values differ";
    }
  ASSERT_GT(rows, 0u) << "no case ran";
}

}  // namespace
}  // namespace hf::validate
