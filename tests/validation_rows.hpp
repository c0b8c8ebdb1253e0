#pragma once
// The GoogleTest side of `hopperflow validate`: every row of every case must pass, and at
// least one row must have run (an empty case list passes nothing).
#include <gtest/gtest.h>

#include <vector>

#include "validate/validation_case.hpp"

namespace hf::validate {

inline void expect_every_row_passes(const std::vector<ValidationCase>& cases) {
  std::size_t rows = 0;
  for (const auto& c : cases)
    for (const auto& r : c.run(Effort::Test)) {
      ++rows;
      EXPECT_TRUE(r.pass) << r.case_name << " " << r.quantity << ": measured " << r.measured << " exact " << r.exact
                          << " rel_error " << r.rel_error << " > tolerance " << r.tolerance;
    }
  ASSERT_GT(rows, 0u) << "no case ran";
}

}  // namespace hf::validate
