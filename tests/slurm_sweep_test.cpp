// Sweeps on a real Slurm cluster: the one-node cluster of scripts/slurm_local.sh, which the ctest
// fixture slurm_cluster starts before this test and stops after it (SLURM_CONF names it). Every
// point runs as a task of one array (its job ids in run.log and in run.h5's /config), the table
// job runs after all of them and reports the point that did not finish, and a task cancelled
// with scancel (SIGTERM: checkpoint, exit 130) is resumed by submitting the sweep again, to the
// same bits as the points never stopped. Where Slurm is not up the test fails, saying why.
#include <gtest/gtest.h>

#include <filesystem>

#include "command_output.hpp"
#include "io/run_file.hpp"
#include "read_text_file.hpp"
#include "same_run_file.hpp"
#include "slurm_cluster.hpp"
#include "small_sweep.hpp"
#include "sweep/point_marker.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace slurm_test;

struct Submission {
  std::string array_job, table_job;
};

Submission submit(const TempDir& dir, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"sweep", "sweep.ini", "--scheduler", "slurm"};
  args.insert(args.end(), extra.begin(), extra.end());
  const CommandOutput r = command_output("cd '" + dir.path.string() + "' && " + hopperflow_command(args));
  EXPECT_EQ(r.code, 0) << r.out;
  return {field(r.out, "array job ([0-9]+):"), field(r.out, "table job ([0-9]+)")};
}

TEST(SlurmSweep, PointsRunAsArrayTasksTheTableJobAfterThemAndACancelledTaskResumesBitwise) {
  const std::string problem = slurm_problem();
  ASSERT_EQ(problem, "") << "Slurm is not usable: " << problem;
  TempDir dir("slurm_sweep");
  write_small_sweep(dir.path);
  const std::vector<std::string> values = {"0.05", "0.1", "0.2"};
  const fs::path cancelled = small_sweep_point(dir.path, "0.05");

  const Submission first = submit(dir);
  ASSERT_FALSE(first.array_job.empty() || first.table_job.empty());
  // Cancelled in its discharge: run.h5 is there, and the checkpoint beside it is the discharge's.
  ASSERT_TRUE(wait_for_files({cancelled / "run.h5", cancelled / "run.checkpoint.h5"}, 90))
      << "task 0 wrote no discharge checkpoint in 90 s; squeue: " << command_output("squeue").out;
  // Slurm's records hold whole seconds and task 0 lives about a second, so that tasks 0 and 1
  // ran at once is seen here, while task 0 is still running (the marker below proves it was).
  const std::string running = command_output("squeue -h -r -j " + first.array_job + " -t RUNNING -o %K").out;
  const CommandOutput cancel = command_output("scancel " + first.array_job + "_0");
  ASSERT_EQ(cancel.code, 0) << cancel.out;
  ASSERT_TRUE(wait_until_done(first.array_job + "," + first.table_job, 120)) << command_output("squeue").out;

  const auto marker = hf::read_point_marker(cancelled.string());
  ASSERT_TRUE(marker);
  ASSERT_EQ(marker->state + " " + marker->step, "interrupted run") << "scancel came after the run had ended";
  EXPECT_EQ(marker->exit_code, 130);
  EXPECT_EQ(marker->job.array_job_id, first.array_job);
  const fs::path logs = dir.path / "out" / "slurm" / "logs";
  const std::string table_log = read_text_file(logs / ("table-" + first.table_job + ".out"));
  EXPECT_TRUE(has(table_log, "output.checkpoint_interval = 0.05  interrupted")) << table_log;
  EXPECT_TRUE(has(table_log, "3 points: 1 interrupted, 2 finished")) << table_log;

  // Slurm's own record: the table job started after every task ended, and failed, as it must
  // with a point not finished. Two 1-CPU tasks ran at once on the 2-CPU node.
  EXPECT_TRUE(has("\n" + running, "\n0\n") && has("\n" + running, "\n1\n")) << "running when task 0 was cancelled:\n" << running;
  const auto tasks = job_records(first.array_job);
  const auto table = job_records(first.table_job);
  ASSERT_EQ(tasks.size(), 3u) << command_output("scontrol show job " + first.array_job).out;
  ASSERT_EQ(table.size(), 1u);
  const auto& t = table.begin()->second;
  EXPECT_EQ(t.at("JobState"), "FAILED");
  for (const auto& [id, f] : tasks) EXPECT_GE(t.at("StartTime"), f.at("EndTime")) << "task " << id;
  EXPECT_EQ(tasks.at("0").at("JobState"), "CANCELLED");
  EXPECT_LE(tasks.at("1").at("StartTime"), tasks.at("0").at("EndTime")) << "tasks 0 and 1 did not run at once";

  // Each point ran as its array task: the ids in run.log, in run.h5 and in Slurm's record agree.
  for (std::size_t k = 0; k < values.size(); ++k) {
    SCOPED_TRACE("point " + values[k]);
    const fs::path point = small_sweep_point(dir.path, values[k]);
    const auto lines = slurm_lines(point);
    ASSERT_EQ(lines.size(), 1u) << read_text_file(point / "run.log");
    EXPECT_EQ(lines[0].array_job, first.array_job);
    EXPECT_EQ(lines[0].task, std::to_string(k));
    EXPECT_EQ(lines[0].job, tasks.at(std::to_string(k)).at("JobId"));
    const auto config = hf::RunFileReader((point / "run.h5").string()).config();
    EXPECT_EQ(config.at("slurm.array_job_id"), first.array_job);
    EXPECT_EQ(config.at("slurm.array_task_id"), std::to_string(k));
    EXPECT_EQ(config.at("slurm.job_id"), lines[0].job);
    EXPECT_TRUE(fs::exists(logs / ("point-" + first.array_job + "_" + std::to_string(k) + ".out")));
  }

  // Submitted again: only the cancelled point, which continues from its checkpoint.
  const Submission again = submit(dir, {"--resume"});
  ASSERT_FALSE(again.array_job.empty() || again.table_job.empty());
  EXPECT_TRUE(has(read_text_file(dir.path / "out" / "slurm" / "points.sbatch"), "#SBATCH --array=0\n"));
  ASSERT_TRUE(wait_until_done(again.array_job + "," + again.table_job, 120)) << command_output("squeue").out;
  EXPECT_EQ(job_records(again.table_job).begin()->second.at("JobState"), "COMPLETED")
      << read_text_file(logs / ("table-" + again.table_job + ".out"));
  const CommandOutput st = command_output(hopperflow_command({"sweep", (dir.path / "sweep.ini").string(), "--status"}));
  EXPECT_TRUE(has(st.out, "3 points: 3 finished")) << st.out;
  EXPECT_TRUE(fs::exists(dir.path / "out" / "figures" / "sweep_four_panels.png"));

  const std::string log = read_text_file(cancelled / "run.log");
  EXPECT_TRUE(has(log, "resume: from step ")) << log;
  const auto lines = slurm_lines(cancelled);
  ASSERT_EQ(lines.size(), 2u) << log;
  EXPECT_EQ(lines[1].array_job, again.array_job);
  const auto config = hf::RunFileReader((cancelled / "run.h5").string()).config();
  EXPECT_EQ(config.at("slurm.array_job_id"), first.array_job);  // the job that made the file
  EXPECT_EQ(config.at("resume.slurm.array_job_id"), again.array_job);
  EXPECT_EQ(config.at("resume.slurm.job_id"), lines[1].job);
  for (const char* v : {"0.1", "0.2"}) {
    SCOPED_TRACE(std::string("the resumed point against the point ") + v);
    expect_same_run_file((cancelled / "run.h5").string(), (small_sweep_point(dir.path, v) / "run.h5").string());
  }
}

}  // namespace
