// The table of a series (analysis/src/sweep_results.hpp): one row per point with an analysis, every
// summary number as a column, the regime from the analysis' status, the run's wall time from its log,
// and each point's provenance in table.h5.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis_output.hpp"
#include "hdf5_util.hpp"
#include "read_text_file.hpp"
#include "sweep_results.hpp"
#include "temp_dir.hpp"

namespace {
namespace fs = std::filesystem;
using namespace hf::analysis;

void write_point(const fs::path& dir, double rate, double period, const std::string& status) {
  fs::create_directories(dir);
  AnalysisResult r;
  r.summary["discharge_rate"] = rate;
  r.summary["period_velocity"] = period;
  r.summary_text["period_velocity_status"] = status;
  r.run_config["contact.kn"] = "1e5";
  r.settings["probe_z"] = "40";
  write_analysis_h5(r, (dir / "analysis.h5").string());
  std::ofstream(dir / "run.log") << "fill: settled after 7.56 time units (75600 steps, 249.5 s), kinetic ...\n"
                                 << "discharge: 1000 steps in 10.25 s, 1e7 grain-steps/s; passed\n"
                                 << "resume: from step 1000\ndischarge: 500 steps in 5 s, 1e7 grain-steps/s\n";
}
}  // namespace

TEST(SweepResults, OneRowPerAnalysedPointWithItsRegimeNumbersAndProvenance) {
  TempDir dir("sweep_results");
  write_point(dir.path / "a", 330.5, 0.61, "periodic");
  write_point(dir.path / "b", 301.25, NAN, "not_significant");
  std::vector<std::string> missing;
  const std::size_t n = write_series_table("stiffness", "contact.kn",
                                           {{"1e5", (dir.path / "a").string()}, {"4e5", (dir.path / "b").string()},
                                            {"1.6e6", (dir.path / "c").string()}},
                                           (dir.path / "out").string(), &missing);
  EXPECT_EQ(n, 2u);
  EXPECT_EQ(missing, std::vector<std::string>{"1.6e6"});
  std::istringstream csv(read_text_file(dir.path / "out" / "table.csv"));
  std::string header, row_a, row_b;
  std::getline(csv, header);
  std::getline(csv, row_a);
  std::getline(csv, row_b);
  EXPECT_EQ(header, "series,key,value,regime,wall_seconds,discharge_rate,period_velocity,period_velocity_status");
  EXPECT_EQ(row_a, "stiffness,contact.kn,1e5,periodic,264.75,330.5,0.60999999999999999,periodic");
  EXPECT_EQ(row_b, "stiffness,contact.kn,4e5,aperiodic,264.75,301.25,nan,not_significant");

  const H5Id h5 = open_file_read((dir.path / "out" / "table.h5").string());
  EXPECT_EQ(read_doubles(h5, "/columns/discharge_rate"), (std::vector<double>{330.5, 301.25}));
  EXPECT_EQ(read_doubles(h5, "/columns/periodic"), (std::vector<double>{1, 0}));
  EXPECT_EQ(read_doubles(h5, "/columns/value"), (std::vector<double>{1e5, 4e5}));
  H5Id p1 = open_group(h5, "/points/1");
  const auto attrs = read_attributes_as_text(p1);
  EXPECT_EQ(attrs.at("regime"), "aperiodic");
  EXPECT_EQ(attrs.at("summary.period_velocity_status"), "not_significant");
  EXPECT_EQ(attrs.at("config.contact.kn"), "1e5");
  EXPECT_EQ(attrs.at("settings.probe_z"), "40");
  EXPECT_FALSE(attrs.at("provenance.analysis_version").empty());
}
