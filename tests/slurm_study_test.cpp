// The whole study on a real Slurm cluster (the fixture's one-node cluster, slurm_cluster.hpp): one
// `hopperflow study --scheduler slurm` submits every series as its job array and table job, and one
// study job that Slurm starts only after every table job has ended; the study job writes the study
// table with every series' rows. Where Slurm is not up the test fails, saying why.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "command_output.hpp"
#include "read_text_file.hpp"
#include "slurm_cluster.hpp"
#include "small_sweep.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace slurm_test;

std::vector<std::string> all_fields(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

TEST(SlurmStudy, EverySeriesAsItsArrayThenOneStudyJobAfterEveryTableJob) {
  const std::string problem = slurm_problem();
  ASSERT_EQ(problem, "") << "Slurm is not usable: " << problem;
  TempDir dir("slurm_study");
  // Two series of the small sweep's base: one point each, in folders of their own.
  write_small_sweep(dir.path, "0.1");
  std::ofstream(dir.path / "second.ini") << "[sweep]\nbase = base.ini\nkey = output.checkpoint_interval\nvalues = 0.2\n"
                                         << "analyze = --probe-z 4\nout = " << (dir.path / "out2").string() << "\n";
  std::ofstream(dir.path / "study.ini") << "[study]\nseries = sweep.ini second.ini\nout = "
                                        << (dir.path / "study").string() << "\n";

  const CommandOutput r = command_output("cd '" + dir.path.string() + "' && " +
                                         hopperflow_command({"study", "study.ini", "--scheduler", "slurm"}));
  ASSERT_EQ(r.code, 0) << r.out;
  const std::vector<std::string> arrays = all_fields(r.out, "array job ([0-9]+):");
  const std::vector<std::string> tables = all_fields(r.out, "table job ([0-9]+)");
  const std::string study = field(r.out, "study job ([0-9]+)");
  ASSERT_EQ(arrays.size(), 2u) << r.out;
  ASSERT_EQ(tables.size(), 2u) << r.out;
  ASSERT_FALSE(study.empty()) << r.out;
  ASSERT_TRUE(wait_until_done(arrays[0] + "," + arrays[1] + "," + tables[0] + "," + tables[1] + "," + study, 240))
      << command_output("squeue").out;

  // Each point ran as the task of its series' array.
  for (const auto& [point, array] : {std::pair{small_sweep_point(dir.path, "0.1"), arrays[0]},
                                     {dir.path / "out2" / "output.checkpoint_interval=0.2", arrays[1]}}) {
    const auto lines = slurm_lines(point);
    ASSERT_EQ(lines.size(), 1u) << point;
    EXPECT_EQ(lines[0].array_job, array) << point;
    EXPECT_TRUE(fs::exists(point / "summary.json")) << point;
  }
  // Slurm's record: the study job started after both table jobs ended, and completed.
  const auto s = job_records(study).begin()->second;
  for (const auto& t : tables) EXPECT_GE(s.at("StartTime"), job_records(t).begin()->second.at("EndTime")) << t;
  EXPECT_EQ(s.at("JobState"), "COMPLETED") << read_text_file(dir.path / "study" / "slurm" / "logs" / ("study-" + study + ".out"));

  // Its table: one row per series, each named.
  const std::string csv = read_text_file(dir.path / "study" / "study_table.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;  // header + 2 rows
  EXPECT_NE(csv.find("\nsweep,output.checkpoint_interval,0.1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nsecond,output.checkpoint_interval,0.2,"), std::string::npos) << csv;
}

}  // namespace
