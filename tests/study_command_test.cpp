// `hopperflow study STUDY.ini`: every series of a study file, run (or submitted) as `hopperflow
// sweep` runs each, then the study step. A bad study file or option is refused naming the key,
// the value and what is accepted, before anything is run or written; the step itself writes the
// study table, the fit and the figures from the finished points.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "command_output.hpp"
#include "read_text_file.hpp"
#include "synthetic_study.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

CommandOutput study_in(const TempDir& dir, const std::vector<std::string>& args) {
  std::vector<std::string> all = {"study"};
  all.insert(all.end(), args.begin(), args.end());
  return command_output("cd '" + dir.path.string() + "' && " + hopperflow_command(all));
}

}  // namespace

TEST(StudyCommand, DryRunPrintsEverySeriesPointsInOrderThenTheStudyStep) {
  TempDir dir("study_dry");
  write_small_study(dir.path);
  const CommandOutput r = study_in(dir, {"study.ini", "--dry-run"});
  ASSERT_EQ(r.code, 0) << r.out;
  const auto s = r.out.find("== series stiffness"), h = r.out.find("== series height"), st = r.out.find("== study");
  ASSERT_TRUE(s != std::string::npos && h != std::string::npos && st != std::string::npos) << r.out;
  EXPECT_TRUE(s < h && h < st) << r.out;
  EXPECT_TRUE(has(r.out, "--set contact.kn=4e4")) << r.out;
  EXPECT_TRUE(has(r.out, "--set hopper.height=11")) << r.out;
  EXPECT_TRUE(has(r.out, "study_figures.py --table " + (dir.path / "out_study" / "study_table.csv").string())) << r.out;
  EXPECT_FALSE(fs::exists(dir.path / "out_study"));
}

TEST(StudyCommand, SlurmDryRunWritesAStudyJobAfterEverySeriesTableJob) {
  TempDir dir("study_slurm");
  write_small_study(dir.path);
  const CommandOutput r = study_in(dir, {"study.ini", "--scheduler", "slurm", "--dry-run", "--sbatch-arg", "--mem=2G"});
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "--dependency=afterany:<table job of stiffness>:<table job of height> ")) << r.out;
  for (const char* series : {"out_stiffness", "out_height"}) {
    EXPECT_TRUE(fs::exists(dir.path / series / "slurm" / "points.sbatch")) << series;
    EXPECT_TRUE(fs::exists(dir.path / series / "slurm" / "table.sbatch")) << series;
  }
  const fs::path script = dir.path / "out_study" / "slurm" / "study.sbatch";
  const std::string text = read_text_file(script);
  for (const std::string& line : {std::string("#SBATCH --mem=2G\n"), "#SBATCH --chdir=" + dir.path.string() + "\n",
                                  std::string("' --table-only\n")})
    EXPECT_TRUE(has(text, line)) << line << " not in\n" << text;
  EXPECT_EQ(command_output("bash -n '" + script.string() + "'").code, 0);
}

TEST(StudyCommand, BadStudyFilesAndOptionsAreRefusedNamingWhatIsAcceptedAndNothingIsWritten) {
  TempDir dir("study_refused");
  write_small_study(dir.path);
  auto study_file = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.path / name) << text;
    return name;
  };
  std::ofstream(dir.path / "kn2.ini") << "[sweep]\nbase = base.ini\nkey = contact.kn\nvalues = 3e4\nout = out_kn2\n";
  std::ofstream(dir.path / "same_out.ini") << "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 50\nout = "
                                           << (dir.path / "out_height").string() << "\n";
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{study_file("a.ini", "[study]\nseries = stiffness.ini\nfoo = 1\n")}, {"unknown key 'study.foo'", "accepted: [study] series, out"}},
      {{study_file("b.ini", "[study]\nout = x\n")}, {"study.series is missing or empty"}},
      {{study_file("c.ini", "[study]\nseries = nope.ini\n")}, {"series 'nope'", "nope.ini' cannot be read"}},
      {{study_file("d.ini", "[study]\nseries = height.ini height.ini\n")}, {"lists 'height' twice"}},
      {{study_file("e.ini", "[study]\nseries = stiffness.ini kn2.ini\n")}, {"'stiffness' and 'kn2' both vary contact.kn"}},
      {{study_file("f.ini", "[study]\nseries = height.ini same_out.ini\n")}, {"series 'same_out' writes into", "as series 'height' does"}},
      {{"study.ini", "--scheduler", "pbs"}, {"--scheduler 'pbs'", "accepted: local, slurm"}},
      {{"study.ini", "--scheduler", "slurm", "--cpus-per-task", "0"}, {"--cpus-per-task '0'", "from 1 to 256"}},
      {{"study.ini", "--time", "1:00:00"}, {"--time '1:00:00'", "only with --scheduler slurm"}},
      {{"study.ini", "--status", "--table-only"}, {"exclude each other"}},
      // A value the second series' points refuse: named with its series, and the first series not run.
      {{"study.ini", "--set", "hopper.angle=95"}, {"series 'stiffness'", "hopper.angle = '95'", "(0, 90)", "nothing run"}},
      {{"study.ini", "--set", "contact.kn=5e4"}, {"series 'stiffness'", "contact.kn is the sweep key"}},
  };
  for (const auto& [args, words] : cases) {
    std::string line;
    for (const auto& a : args) line += a + " ";
    const CommandOutput r = study_in(dir, args);
    EXPECT_EQ(r.code, 2) << line << "\n" << r.out;
    for (const auto& w : words) EXPECT_TRUE(has(r.out, w)) << line << ": '" << w << "' not in\n" << r.out;
    for (const char* out : {"out_stiffness", "out_height", "out_study", "out_kn2"})
      EXPECT_FALSE(fs::exists(dir.path / out)) << line << " wrote " << out;
  }
}

TEST(StudyCommand, AnEarlierRunOfALaterSeriesIsNotOverwrittenAndNothingRuns) {
  TempDir dir("study_keep");
  write_small_study(dir.path);
  const fs::path earlier = dir.path / "out_height" / "hopper.height=9";
  fs::create_directories(earlier);
  std::ofstream(earlier / "run.h5") << "earlier";
  const CommandOutput r = study_in(dir, {"study.ini"});
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, "series 'height'") && has(r.out, "nothing run")) << r.out;
  EXPECT_EQ(read_text_file(earlier / "run.h5"), "earlier");
  EXPECT_FALSE(fs::exists(dir.path / "out_stiffness"));  // the first series did not start either
}

TEST(StudyCommand, TableOnlyWritesTheStudyTableTheFitAndTheFiguresFromTheFinishedPoints) {
  TempDir dir("study_step");
  write_small_study(dir.path);
  write_small_study_points(dir.path);
  const CommandOutput r = study_in(dir, {"study.ini", "--table-only"});
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* part : {"series stiffness: 3 of 3 points finished", "series height: 3 of 3 points finished",
                           "6 rows", "over 4 periodic points (1 degree of freedom)", "not used: height hopper.height=9 (the same run config as", "a = -0.5 +- ",
                           "not used: height hopper.height=11 (aperiodic (period_velocity_status = not_significant))"})
    EXPECT_TRUE(has(r.out, part)) << part << " not in\n" << r.out;
  const fs::path out = dir.path / "out_study";
  for (const char* f : {"study_table.csv", "study_table.h5", "period_fit.json", "figures/regime_stiffness.png",
                        "figures/regime_height.pdf", "figures/period_fit.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // A point not finished is reported and fails the step (exit 1), the others still tabulated.
  fs::remove(dir.path / "out_height" / "hopper.height=9" / "summary.json");
  const CommandOutput later = study_in(dir, {"study.ini", "--table-only"});
  EXPECT_EQ(later.code, 1) << later.out;
  EXPECT_TRUE(has(later.out, "series height: 2 of 3 points finished")) << later.out;
}
