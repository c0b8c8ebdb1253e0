// summary.json keeps the axial COV profiles every ~0.1 D (analysis_output.cpp), so that a series'
// COV-profile figure can be drawn from the committed summaries once the analysis.h5 files are gone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "analysis_output.hpp"
#include "analysis_result.hpp"
#include "json_read.hpp"

namespace {
using namespace hf::analysis;

const JsonValue* member(const JsonValue& object, const std::string& name) {
  for (const auto& [k, v] : object.members)
    if (k == name) return &v;
  return nullptr;
}

// An axis every 0.01 D from 0 to 2 (201 points, as the study samples it) with known profiles.
AnalysisResult result_with_axis() {
  AnalysisResult r;
  std::vector<double> z, speed, coordination;
  for (int i = 0; i <= 200; ++i) {
    z.push_back(0.01 * i);
    speed.push_back(0.1 + 1.0 / (3.0 + i));
    coordination.push_back(i == 37 ? NAN : std::sqrt(2.0 + i));  // NaN: a height with a zero mean
  }
  r.put("/grid/axis/z", z, {z.size()}, "D", "heights of the axis points");
  r.put("/axis/cov/speed", speed, {z.size()}, "1", "COV of speed");
  r.put("/axis/cov/coordination", coordination, {z.size()}, "1", "COV of coordination");
  r.summary["velocity_cov"] = 0.3;
  r.run_config["contact.kn"] = "1e5";
  return r;
}

TEST(SummaryJson, KeepsTheAxialCovProfilesEveryTenthOfADiameter) {
  const AnalysisResult r = result_with_axis();
  const JsonValue doc = parse_json(summary_json(r));
  const JsonValue* p = member(doc, "axis_cov_profiles");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->kind, JsonValue::Kind::Object);
  for (const char* name : {"z", "speed", "coordination"}) {
    const JsonValue* column = member(*p, name);
    ASSERT_NE(column, nullptr) << name;
    const std::string path = std::string(name) == "z" ? "/grid/axis/z" : std::string("/axis/cov/") + name;
    const std::vector<double>& full = r.get(path);
    // Every 10th point of the 0.01 D axis: 0, 0.1, ..., 2.0.
    ASSERT_EQ(column->items.size(), 21u) << name;
    for (std::size_t k = 0; k < column->items.size(); ++k) {
      const double want = full[10 * k];
      const JsonValue& got = column->items[k];
      if (std::isnan(want)) {
        EXPECT_EQ(got.kind, JsonValue::Kind::Null) << name << " " << k;
        continue;
      }
      ASSERT_EQ(got.kind, JsonValue::Kind::Number) << name << " " << k;
      // json_number's 12 significant digits: within half a unit of the 12th.
      EXPECT_NEAR(std::strtod(got.text.c_str(), nullptr), want, 5e-12 * std::fabs(want)) << name << " " << k;
    }
  }
  // The scalars are still plain members: the table reads them as before.
  ASSERT_NE(member(doc, "velocity_cov"), nullptr);
  EXPECT_EQ(member(doc, "velocity_cov")->text, "0.3");
}

TEST(SummaryJson, AnAxisCoarserThanATenthIsKeptWhole) {
  AnalysisResult r;
  r.put("/grid/axis/z", {0, 0.25, 0.5}, {3}, "D", "");
  r.put("/axis/cov/speed", {1, 2, 3}, {3}, "1", "");
  r.put("/axis/cov/coordination", {4, 5, 6}, {3}, "1", "");
  const JsonValue doc = parse_json(summary_json(r));
  const JsonValue* p = member(doc, "axis_cov_profiles");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(member(*p, "z")->items.size(), 3u);
  EXPECT_EQ(member(*p, "coordination")->items[2].text, "6");
}

TEST(SummaryJson, HasNoProfilesWhenTheAnalysisHasNoAxis) {
  AnalysisResult r;
  r.summary["velocity_cov"] = 0.3;
  const JsonValue doc = parse_json(summary_json(r));
  EXPECT_EQ(member(doc, "axis_cov_profiles"), nullptr);
  EXPECT_NE(member(doc, "velocity_cov"), nullptr);
}

}  // namespace
