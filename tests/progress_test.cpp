// The progress line's rate and ETA: a stage that resumes from a checkpoint starts at its
// checkpoint's simulated time, and its ETA must come from what this process has simulated; a
// stage whose total is only a limit (the fill) gives no percentage and its ETA as a bound.
#include <gtest/gtest.h>

#include <sstream>

#include "app/progress.hpp"

namespace {

TEST(Progress, EtaOfAFreshStageFromTheSimulatedTimeSoFar) {
  std::ostringstream out;
  hf::app::Progress p("discharge", 7.0, out, false);
  p.update(0.0, 0, 100);
  // 1 of 7 time units in 10 s: 6 more take 60 s.
  EXPECT_NE(p.line(1.0, 1000, 100, 10.0).find("ETA 1m00s"), std::string::npos) << p.line(1.0, 1000, 100, 10.0);
}

TEST(Progress, EtaOfAResumedStageCountsFromItsFirstUpdate) {
  std::ostringstream out;
  hf::app::Progress p("discharge", 7.0, out, false);
  p.update(0.9, 0, 100);  // resumed at t = 0.9
  // 0.1 time units in 10 s since the resume: the remaining 6 take 600 s (not 6.0 * 10 / 1.0).
  const std::string l = p.line(1.0, 10000, 100, 10.0);
  EXPECT_NE(l.find("ETA 10m00s"), std::string::npos) << l;
  EXPECT_NE(l.find("1000 steps/s"), std::string::npos) << l;
}

TEST(Progress, NoEtaBeforeAnyTimeIsSimulated) {
  std::ostringstream out;
  hf::app::Progress p("discharge", 7.0, out, false);
  p.update(2.0, 0, 100);
  EXPECT_NE(p.line(2.0, 0, 100, 5.0).find("ETA --"), std::string::npos);
}

TEST(Progress, AStageThatEndsBeforeItsLimitSaysSoAndBoundsItsEta) {
  std::ostringstream out;
  hf::app::Progress p("fill", 50.0, out, false, "", true);
  p.update(0.0, 0, 50000);
  EXPECT_EQ(p.line(0.0, 0, 50000, 0.0), "fill  t = 0 (at most 50)  -- steps/s  50000 grains  ETA --");
  const std::string detail = hf::app::settling_detail(0.0583694, 1e-3);
  EXPECT_EQ(detail, "KE/grain 0.0584 (settled below 0.001)");
  p.update(5.0, 35000, 50000, detail);
  // 5 of at most 50 time units in 100 s: at most 45 more take 900 s.
  EXPECT_EQ(p.line(5.0, 35000, 50000, 100.0),
            "fill  t = 5 (at most 50)  350 steps/s  50000 grains  KE/grain 0.0584 (settled below 0.001)  ETA at most 15m00s");
}

TEST(Progress, AStageThatRunsToItsTotalKeepsItsPercentage) {
  std::ostringstream out;
  hf::app::Progress p("discharge", 10.0, out, false);
  p.update(0.0, 0, 49288);
  EXPECT_EQ(p.line(2.5, 250000, 49000, 2000.0), "discharge  t = 2.5 / 10 ( 25%)  125 steps/s  49000 grains  ETA 1h40m");
}

}  // namespace
