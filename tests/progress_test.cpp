// The progress line's rate and ETA: a stage that resumes from a checkpoint starts at its
// checkpoint's simulated time, and its ETA must come from what this process has simulated.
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

}  // namespace
