// The findings table printed by `hopperflow analyze` shows summary.json's numbers and texts: each
// number read back from the table equals the one summary_json() writes, to the table's 4 digits.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "analysis_output.hpp"
#include "findings_table.hpp"

using namespace hf::analysis;

namespace {
// The raw JSON text of "key": value in summary.json (a number, null or a quoted string, unquoted).
std::string json_value(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const auto at = json.find(tag);
  if (at == std::string::npos) return "(absent)";
  const auto begin = at + tag.size();
  if (json[begin] == '"') return json.substr(begin + 1, json.find('"', begin + 1) - begin - 1);
  return json.substr(begin, json.find_first_of(",\n", begin) - begin);
}

// A table number equals summary.json's to the table's 4 significant digits; "-" stands for null.
void expect_same_number(const std::string& shown, const std::string& json, const std::string& key) {
  const std::string expected = json_value(json, key);
  if (expected == "null") {
    EXPECT_EQ(shown, "-") << key;
    return;
  }
  const double v = std::stod(expected);
  EXPECT_NEAR(std::stod(shown), v, 5e-4 * std::abs(v)) << key << ": table " << shown << ", summary.json " << expected;
}

std::vector<std::string> tokens_of_line_starting(const std::string& table, const std::string& start) {
  std::istringstream lines(table);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind(start, 0) == 0) {
      std::istringstream words(line);
      std::vector<std::string> t;
      for (std::string w; words >> w;) t.push_back(w);
      return t;
    }
  ADD_FAILURE() << "no line starting '" << start << "' in\n" << table;
  return {};
}
}  // namespace

TEST(AnalysisFindingsTable, ShowsTheNumbersOfSummaryJson) {
  AnalysisResult r;
  r.summary = {{"probe_z", 40},
               {"window_start", 5},
               {"window_end", 7},
               {"max_lag", 1.0},
               {"period_velocity", 0.70123456},
               {"peak_lag_velocity", 0.70123456},
               {"max_autocorrelation_velocity", 0.912345},
               {"band_velocity", 0.7012},
               {"onset_z_velocity", 12.345678},
               {"period_coordination", NAN},
               {"peak_lag_coordination", 0.4187},
               {"max_autocorrelation_coordination", 0.31},
               {"band_coordination", 0.1234567},
               {"onset_z_coordination", NAN},
               {"lag_velocity_coordination", -0.2012},
               {"velocity_cov", 0.14142},
               {"coordination_cov", 0.0713},
               {"discharge_rate", 332.912},
               {"discharge_r2", 0.99997},
               {"solid_fraction_body_mean", 0.61234},
               {"coordination_body_mean", 5.4321},
               {"stack_periods", 2},
               {"stack_periods_requested", 10},
               {"periods_in_window", 2.857}};
  r.summary_text = {{"period_velocity_status", "periodic"},
                    {"period_coordination_status", "below_threshold"},
                    {"lag_velocity_coordination_text", "velocity leads coordination by 0.20 T"}};
  const std::string table = findings_table(r), json = summary_json(r);
  for (const char* q : {"velocity", "coordination"}) {
    const std::string k = q;
    const auto t = tokens_of_line_starting(table, "  " + k + " ");
    ASSERT_EQ(t.size(), 7u) << table;
    EXPECT_EQ(t[1], json_value(json, "period_" + k + "_status"));
    expect_same_number(t[2], json, "period_" + k);
    expect_same_number(t[3], json, "peak_lag_" + k);
    expect_same_number(t[4], json, "max_autocorrelation_" + k);
    expect_same_number(t[5], json, "band_" + k);
    expect_same_number(t[6], json, "onset_z_" + k);
  }
  const auto lag = tokens_of_line_starting(table, "  lag ");
  EXPECT_NE(table.find(json_value(json, "lag_velocity_coordination_text")), std::string::npos);
  expect_same_number(lag[lag.size() - 2].substr(1), json, "lag_velocity_coordination");  // "(-0.2012 T)"
  const auto cov = tokens_of_line_starting(table, "  COV ");  // COV velocity X, coordination Y
  expect_same_number(cov[2].substr(0, cov[2].size() - 1), json, "velocity_cov");
  expect_same_number(cov[4], json, "coordination_cov");
  const auto discharge = tokens_of_line_starting(table, "  discharge ");
  expect_same_number(discharge[1], json, "discharge_rate");
  const auto body = tokens_of_line_starting(table, "  body ");  // body solid fraction X, coordination Y
  expect_same_number(body[3].substr(0, body[3].size() - 1), json, "solid_fraction_body_mean");
  expect_same_number(body[5], json, "coordination_body_mean");
  // stacking N periods stacked of M asked; W periods in the window
  const auto stacking = tokens_of_line_starting(table, "  stacking ");
  expect_same_number(stacking[1], json, "stack_periods");
  expect_same_number(stacking[5], json, "stack_periods_requested");
  expect_same_number(stacking[7], json, "periods_in_window");
}
