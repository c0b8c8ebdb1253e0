// The in-situ record's axis (eulerian_points.hpp, eulerian_layout.hpp): the points a top gives,
// and that a recorded axis rebuilds to itself from the top it records, as the reader and a
// resumed run's sampler rebuild it.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "eulerian_layout.hpp"
#include "sampling_grid.hpp"

using namespace hf::analysis;

TEST(AnalysisEulerianPoints, TheAxisHoldsEverySpacingFromTheOutletToTheTop) {
  EXPECT_EQ(make_axis_grid(2.25, 0.5), (std::vector<double>{0, 0.5, 1, 1.5, 2}));
  EXPECT_EQ(make_axis_grid(2.0, 0.5), (std::vector<double>{0, 0.5, 1, 1.5, 2})) << "a top on the grid is a point";
  EXPECT_EQ(make_axis_grid(0, 0.5), (std::vector<double>{0}));
  EXPECT_TRUE(make_axis_grid(-0.2, 0.5).empty()) << "a surface below the outlet";
}

TEST(AnalysisEulerianPoints, ARecordedAxisRebuildsToItselfFromItsTopEmptyOrNot) {
  const HopperGeometry hopper{10, 70, 64};
  AnalysisSettings s;
  for (const double top : {-3.0, 0.0, 17.3, 40.0, 64.0}) {
    const EulerianPoints made(hopper, s, top);
    const EulerianPoints rebuilt(hopper, s, recorded_axis_top(made.axis_z));
    EXPECT_EQ(rebuilt.axis_z, made.axis_z) << "top " << top;
  }
}

TEST(AnalysisEulerianPoints, AnAxisOfMoreThanTenMillionPointsIsRefusedNotCast) {
  EXPECT_THROW(make_axis_grid(1e300, 0.5), std::invalid_argument);
  EXPECT_THROW(make_axis_grid(std::numeric_limits<double>::infinity(), 0.5), std::invalid_argument);
  EXPECT_THROW(make_axis_grid(std::numeric_limits<double>::quiet_NaN(), 0.5), std::invalid_argument);
  EXPECT_THROW(make_axis_grid(64, 1e-6), std::invalid_argument);
  EXPECT_EQ(make_axis_grid(64, 1e-5).size(), 6400001u);
}
