// The in-situ record's axis (eulerian_points.hpp, sampling_grid.hpp): the points a top gives, the
// top the sampler chooses, and the reader's check of a recorded axis' last point, from which it
// rebuilds the axis as a resumed run's sampler does.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "eulerian_points.hpp"
#include "sampling_grid.hpp"

using namespace hf::analysis;

TEST(AnalysisEulerianPoints, TheAxisHoldsEverySpacingFromTheOutletToTheTop) {
  EXPECT_EQ(make_axis_grid(2.25, 0.5), (std::vector<double>{0, 0.5, 1, 1.5, 2}));
  EXPECT_EQ(make_axis_grid(2.0, 0.5), (std::vector<double>{0, 0.5, 1, 1.5, 2})) << "a top on the grid is a point";
  EXPECT_EQ(make_axis_grid(0, 0.5), (std::vector<double>{0}));
  EXPECT_TRUE(make_axis_grid(-0.2, 0.5).empty());
  EXPECT_TRUE(make_axis_grid(-1e300, 0.5).empty()) << "below the outlet, however far";
}

TEST(AnalysisEulerianPoints, AnAxisRebuildsToItselfFromItsLastPoint) {
  const HopperGeometry hopper{10, 70, 64};
  const AnalysisSettings s;
  for (const double top : {0.0, 17.3, 40.0, 64.0}) {
    const EulerianPoints made(hopper, s, top);
    ASSERT_FALSE(made.axis_z.empty());
    EXPECT_EQ(EulerianPoints(hopper, s, made.axis_z.back()).axis_z, made.axis_z) << "top " << top;
  }
}

TEST(AnalysisEulerianPoints, TheSamplersTopIsInTheHopperAndItsLastPointPassesTheReadersCheck) {
  const HopperGeometry hopper{10, 70, 19.9};
  const AnalysisSettings s;  // axis every 0.01 D
  Frame first;
  first.resize(1);
  first.coordination[0] = 3;
  first.z[0] = -1.5;  // a pile all below the outlet
  EXPECT_EQ(axis_top(first, hopper, s), 0.0) << "the axis keeps its point at the outlet";
  first.z[0] = 30;
  EXPECT_EQ(axis_top(first, hopper, s), hopper.height) << "a surface above the hopper";
  first.coordination[0] = 0;
  first.z[0] = 12;
  EXPECT_EQ(axis_top(first, hopper, s), hopper.height) << "no grain in contact near the axis: no surface";

  // 1990 * 0.01 is 19.900000000000002: the last point of a sound record can pass H by an ulp.
  const double last = make_axis_grid(hopper.height, s.axis_spacing).back();
  EXPECT_GT(last, hopper.height);
  EXPECT_TRUE(possible_axis_end(last, hopper, s));
  EXPECT_TRUE(possible_axis_end(0, hopper, s));
  for (const double z : {-0.5, hopper.height + 0.02, 1e300, std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()})
    EXPECT_FALSE(possible_axis_end(z, hopper, s)) << z;
}

TEST(AnalysisEulerianPoints, AnAxisOfMoreThanTenMillionPointsIsRefusedNotCast) {
  EXPECT_THROW(make_axis_grid(1e300, 0.5), std::invalid_argument);
  EXPECT_THROW(make_axis_grid(std::numeric_limits<double>::infinity(), 0.5), std::invalid_argument);
  EXPECT_THROW(make_axis_grid(std::numeric_limits<double>::quiet_NaN(), 0.5), std::invalid_argument);
  EXPECT_THROW(make_axis_grid(64, 1.0 / 262144), std::invalid_argument);  // 16,777,216 points
  EXPECT_EQ(make_axis_grid(64, 1.0 / 131072).size(), 8388609u);           // exact in binary
}
