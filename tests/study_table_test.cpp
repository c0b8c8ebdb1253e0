// The study step's table and fit (analysis/src/study_table.hpp): every series' rows in one table
// keeping their series, key and value; the fit over the contact.kn and hopper.height series from
// each run's config, written into study_table.h5 (/period_fit) and period_fit.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "hdf5_util.hpp"
#include "read_text_file.hpp"
#include "study_table.hpp"
#include "sweep_results.hpp"
#include "synthetic_study.hpp"
#include "temp_dir.hpp"

namespace {
namespace fs = std::filesystem;
using namespace hf::analysis;

std::vector<StudySeries> small_study_series(const fs::path& d) {
  return {{"stiffness", "contact.kn",
           {{"1e4", (d / "out_stiffness/contact.kn=1e4").string()},
            {"2e4", (d / "out_stiffness/contact.kn=2e4").string()},
            {"4e4", (d / "out_stiffness/contact.kn=4e4").string()}}},
          {"height", "hopper.height",
           {{"7", (d / "out_height/hopper.height=7").string()},
            {"9", (d / "out_height/hopper.height=9").string()},
            {"11", (d / "out_height/hopper.height=11").string()},
            {"13", (d / "out_height/hopper.height=13").string()}}}};  // 13: no analysis yet
}
}  // namespace

TEST(StudyTable, AllSeriesRowsInOneTableAndThePeriodFitOfItsPeriodicPoints) {
  TempDir dir("study_table");
  write_small_study_points(dir.path);
  const StudyTable t = write_study_table(small_study_series(dir.path), (dir.path / "out").string());
  EXPECT_EQ(t.rows, 6u);
  EXPECT_EQ(t.missing, std::vector<std::string>{"height hopper.height=13"});
  ASSERT_TRUE(t.fit.fitted) << t.fit.refusal;
  // Not in it: the height series' H = 9, the same run config as the stiffness series' k_n = 1e4 (one
  // measurement, counted once), and the aperiodic H = 11.
  EXPECT_EQ(t.fit.used.size(), 4u);
  ASSERT_EQ(t.fit.unusable.size(), 2u);
  EXPECT_EQ(t.fit.unusable[0].label, "height hopper.height=9");
  EXPECT_EQ(t.fit.unusable[0].why, "the same run config as stiffness contact.kn=1e4, counted once");
  EXPECT_EQ(t.fit.unusable[1].label, "height hopper.height=11");
  EXPECT_NEAR(t.fit.a, kStudyA, 1e-9);
  EXPECT_NEAR(t.fit.b, kStudyB, 1e-9);
  EXPECT_NEAR(t.fit.c, kStudyC, 1e-8);

  std::istringstream csv(read_text_file(dir.path / "out" / "study_table.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("series,key,value,regime,wall_seconds,", 0), 0u) << header;
  std::vector<std::string> starts;  // series,key,value, of each row
  while (std::getline(csv, line)) {
    std::size_t end = 0;
    for (int field = 0; field < 3; ++field) end = line.find(',', end) + 1;
    starts.push_back(line.substr(0, end));
  }
  EXPECT_EQ(starts, (std::vector<std::string>{"stiffness,contact.kn,1e4,", "stiffness,contact.kn,2e4,",
                                              "stiffness,contact.kn,4e4,", "height,hopper.height,7,",
                                              "height,hopper.height,9,", "height,hopper.height,11,"}));

  const H5Id h5 = open_file_read((dir.path / "out" / "study_table.h5").string());
  H5Id fit = open_group(h5, "/period_fit");
  const auto attrs = read_attributes_as_text(fit);
  EXPECT_EQ(attrs.at("status"), "fitted");
  EXPECT_EQ(attrs.at("uncertainty"), "defined");
  EXPECT_NEAR(read_double_attribute(fit, "a"), kStudyA, 1e-9);
  EXPECT_EQ(read_double_attribute(fit, "degrees_of_freedom"), 1);
  EXPECT_EQ(read_doubles(h5, "/period_fit/used/height"), (std::vector<double>{9, 9, 9, 7}));
  H5Id row = open_group(h5, "/points/3");
  EXPECT_EQ(read_attributes_as_text(row).at("series"), "height");

  const std::string json = read_text_file(dir.path / "out" / "period_fit.json");
  for (const char* part : {"\"status\": \"fitted\"", "\"degrees_of_freedom\": 1", "\"label\": \"height hopper.height=7\"",
                           "{\"label\": \"height hopper.height=11\", \"why\": \"aperiodic (period_velocity_status = not_significant)\"}"})
    EXPECT_NE(json.find(part), std::string::npos) << part << " not in\n" << json;
}

TEST(StudyTable, ARefusedFitIsWrittenAsRefusedWithItsReason) {
  TempDir dir("study_refused");
  write_small_study_points(dir.path);
  std::vector<StudySeries> only_stiffness = small_study_series(dir.path);
  only_stiffness.pop_back();  // H = 9 at every point: b is not determined
  const StudyTable t = write_study_table(only_stiffness, (dir.path / "out").string());
  EXPECT_FALSE(t.fit.fitted);
  const std::string json = read_text_file(dir.path / "out" / "period_fit.json");
  EXPECT_NE(json.find("\"status\": \"refused\""), std::string::npos) << json;
  EXPECT_NE(json.find("every usable point has H = 9, so b is not determined"), std::string::npos) << json;
  EXPECT_NE(json.find("\"a\": null"), std::string::npos) << json;
}

// Points of an earlier session whose analysis.h5 is gone but whose summary.json was committed and
// restored (scripts/restore_study_points.sh): the same rows, regimes and fit, to summary.json's
// 12 significant digits, each row saying where it came from.
TEST(StudyTable, TheSameRowsAndFitFromTheSummariesAloneWhenTheAnalysisFilesAreGone) {
  TempDir dir("study_from_summaries");
  write_small_study_points(dir.path);
  const StudyTable from_h5 = write_study_table(small_study_series(dir.path), (dir.path / "out_h5").string());
  for (const auto& e : fs::recursive_directory_iterator(dir.path))
    if (e.path().filename() == "analysis.h5" && e.path().string().find("out_h5") == std::string::npos)
      fs::remove(e.path());
  const StudyTable from_json = write_study_table(small_study_series(dir.path), (dir.path / "out_json").string());
  EXPECT_EQ(from_json.rows, from_h5.rows);
  EXPECT_EQ(from_json.missing, from_h5.missing);
  ASSERT_TRUE(from_json.fit.fitted) << from_json.fit.refusal;
  EXPECT_EQ(from_json.fit.used.size(), from_h5.fit.used.size());
  EXPECT_EQ(from_json.fit.unusable.size(), from_h5.fit.unusable.size());
  EXPECT_NEAR(from_json.fit.a, from_h5.fit.a, 1e-10);
  EXPECT_NEAR(from_json.fit.b, from_h5.fit.b, 1e-10);
  EXPECT_NEAR(from_json.fit.c / from_h5.fit.c, 1, 1e-10);

  auto lines = [](const fs::path& csv) {
    std::istringstream in(read_text_file(csv));
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  auto fields = [](const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f);
    return out;
  };
  const auto a = lines(dir.path / "out_h5" / "study_table.csv"), b = lines(dir.path / "out_json" / "study_table.csv");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0], b[0]) << "the same columns";
  const auto header = fields(a[0]);
  for (std::size_t row = 1; row < a.size(); ++row) {
    const auto x = fields(a[row]), y = fields(b[row]);
    ASSERT_EQ(x.size(), y.size()) << a[row] << "\n" << b[row];
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (header[k] == "wall_seconds") continue;  // from run.log, which neither kind of point has here
      double u = 0, v = 0;
      if (is_number(x[k], u) && is_number(y[k], v) && std::isfinite(u))
        EXPECT_NEAR(v, u, 1e-11 * std::abs(u)) << header[k] << " of row " << row;
      else
        EXPECT_EQ(y[k], x[k]) << header[k] << " of row " << row;
    }
  }
  const H5Id h5 = open_file_read((dir.path / "out_json" / "study_table.h5").string());
  H5Id row = open_group(h5, "/points/0");
  EXPECT_EQ(read_attributes_as_text(row).at("provenance.row_source"), "summary.json");
}
