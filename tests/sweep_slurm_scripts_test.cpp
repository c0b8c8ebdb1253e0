// `hopperflow sweep --scheduler slurm` without a cluster (--dry-run): the batch scripts it
// writes into the sweep's output folder (one array task per point not finished, threads from
// the allocation, the table job after it) are valid bash, and every bad option is refused
// naming the option, the value and what is accepted, before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "command_output.hpp"
#include "read_text_file.hpp"
#include "small_sweep.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// `hopperflow sweep sweep.ini ARGS` started in the test's folder (the jobs' working folder).
CommandOutput sweep_in(const TempDir& dir, const std::vector<std::string>& args) {
  std::vector<std::string> all = {"sweep", "sweep.ini"};
  all.insert(all.end(), args.begin(), args.end());
  return command_output("cd '" + dir.path.string() + "' && " + hopperflow_command(all));
}

TEST(SweepSlurmScripts, DryRunWritesAnArrayOfEveryPointAndATableJobAsValidBashAndSubmitsNothing) {
  TempDir dir("slurm_scripts");
  write_small_sweep(dir.path);
  const CommandOutput r = sweep_in(dir, {"--scheduler", "slurm", "--dry-run", "--partition", "long", "--time", "1-02:00:00",
                                         "--cpus-per-task", "2", "--sbatch-arg", "--mem=4G",
                                         "--sbatch-arg=--account=granular", "--set", "sample.seed=5"});
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "(dry run: nothing submitted)")) << r.out;
  EXPECT_FALSE(has(r.out, "\narray job ")) << r.out;  // the line of a submitted array
  const fs::path slurm = dir.path / "out" / "slurm";
  const std::string points = read_text_file(slurm / "points.sbatch"), table = read_text_file(slurm / "table.sbatch");
  for (const std::string& line : std::vector<std::string>{
           "#SBATCH --array=0,1,2\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=long\n",
        "#SBATCH --time=1-02:00:00\n", "#SBATCH --mem=4G\n", "#SBATCH --account=granular\n",
        "#SBATCH --chdir=" + dir.path.string() + "\n", "#SBATCH --output=" + (slurm / "logs").string() + "/point-%A_%a.out\n",
        "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}\n", "values=('0.05' '0.1' '0.2')",
        "--point \"${values[$SLURM_ARRAY_TASK_ID]}\" --resume --set 'sample.seed=5' --set \"run.threads=$OMP_NUM_THREADS\"\n"})
    EXPECT_TRUE(has(points, line)) << line << " not in\n" << points;
  for (const std::string& line : std::vector<std::string>{"#SBATCH --partition=long\n", "#SBATCH --mem=4G\n", " --table-only\n",
                                 "#SBATCH --output=" + (slurm / "logs").string() + "/table-%j.out\n"})
    EXPECT_TRUE(has(table, line)) << line << " not in\n" << table;
  EXPECT_FALSE(has(table, "--array")) << table;
  EXPECT_TRUE(fs::is_directory(slurm / "logs"));  // sbatch would not make it, and the tasks' logs would be lost
  for (const char* script : {"points.sbatch", "table.sbatch"}) {
    const CommandOutput syntax = command_output("bash -n '" + (slurm / script).string() + "'");
    EXPECT_EQ(syntax.code, 0) << script << ": " << syntax.out;
  }
  // The task's command, as bash expands it for task 1 with 2 CPUs, names the point 0.1.
  const CommandOutput expanded = command_output(
      "cd '" + dir.path.string() + "' && SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=2 bash -c \"$(sed 's/^exec /echo /' '" +
      (slurm / "points.sbatch").string() + "')\"");
  EXPECT_TRUE(has(expanded.out, " --point 0.1 --resume --set sample.seed=5 --set run.threads=2")) << expanded.out;
}

TEST(SweepSlurmScripts, ResumeLeavesFinishedPointsOutOfTheArray) {
  TempDir dir("slurm_resume");
  write_small_sweep(dir.path);
  fs::create_directories(small_sweep_point(dir.path, "0.1"));
  std::ofstream(small_sweep_point(dir.path, "0.1") / "summary.json") << "{}";
  const CommandOutput r = sweep_in(dir, {"--scheduler", "slurm", "--dry-run", "--resume"});
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(read_text_file(dir.path / "out" / "slurm" / "points.sbatch"), "#SBATCH --array=0,2\n"));
}

TEST(SweepSlurmScripts, BadOptionsAreRefusedNamingOptionValueAndWhatIsAcceptedBeforeAnythingIsWritten) {
  TempDir dir("slurm_refused");
  write_small_sweep(dir.path);
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"--scheduler", "pbs"}, {"--scheduler 'pbs'", "accepted: local, slurm"}},
      {{"--scheduler", "slurm", "--time", "90"}, {"--time '90'", "HH:MM:SS or D-HH:MM:SS"}},
      {{"--scheduler", "slurm", "--time", "01:60:00"}, {"--time '01:60:00'", "00 to 59"}},
      {{"--scheduler", "slurm", "--time", "0:00:00"}, {"--time '0:00:00'", "more than zero"}},
      {{"--scheduler", "slurm", "--cpus-per-task", "0"}, {"--cpus-per-task '0'", "from 1 to 256"}},
      {{"--scheduler", "slurm", "--cpus-per-task", "257"}, {"--cpus-per-task '257'", "from 1 to 256"}},
      {{"--scheduler", "slurm", "--cpus-per-task", "two"}, {"--cpus-per-task 'two'", "from 1 to 256"}},
      {{"--scheduler", "slurm", "--partition", "a b"}, {"--partition 'a b'", "accepted: a partition name"}},
      {{"--scheduler", "slurm", "--sbatch-arg", "--array=1-3"}, {"--sbatch-arg '--array=1-3'", "set by the sweep itself"}},
      {{"--scheduler", "slurm", "--sbatch-arg", "-c4"}, {"--sbatch-arg '-c4'", "set by the sweep itself"}},
      {{"--scheduler", "slurm", "--sbatch-arg", "mem=4G"}, {"--sbatch-arg 'mem=4G'", "one sbatch option"}},
      {{"--scheduler", "slurm", "--set", "run.threads=4"}, {"--set 'run.threads=4'", "--cpus-per-task N"}},
      {{"--partition", "long"}, {"--partition 'long'", "only with --scheduler slurm"}},
      {{"--sbatch-arg", "--mem=4G"}, {"--sbatch-arg '--mem=4G'", "only with --scheduler slurm"}},
      {{"--scheduler", "slurm", "--status"}, {"--status", "without --scheduler"}},
      {{"--status", "--table-only"}, {"exclude each other"}},
      {{"--point", "0.3"}, {"--point 0.3: not one of the sweep's values of output.checkpoint_interval",
                            "(accepted, as the sweep file spells them: 0.05 0.1 0.2)"}},
  };
  for (const auto& [args, words] : cases) {
    std::string line;
    for (const auto& a : args) line += a + " ";
    const CommandOutput r = sweep_in(dir, args);
    EXPECT_EQ(r.code, 2) << line << "\n" << r.out;
    for (const auto& w : words) EXPECT_TRUE(has(r.out, w)) << line << ": '" << w << "' not in\n" << r.out;
    EXPECT_FALSE(fs::exists(dir.path / "out")) << line << " wrote " << (dir.path / "out");
  }
}

TEST(SweepSlurmScripts, NoSbatchOnThePathIsAnErrorSayingSoAndNothingIsSubmitted) {
  TempDir dir("slurm_no_sbatch");
  write_small_sweep(dir.path);
  const CommandOutput r = command_output("cd '" + dir.path.string() + "' && env PATH=/nonexistent " +
                                         hopperflow_command({"sweep", "sweep.ini", "--scheduler", "slurm"}));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r.out, "sbatch of the points' array failed") && has(r.out, "sbatch: cannot be started")) << r.out;
  EXPECT_FALSE(has(r.out, "\narray job ")) << r.out;
  EXPECT_FALSE(fs::exists(dir.path / "out" / "slurm" / "submissions.log"));
}

}  // namespace
