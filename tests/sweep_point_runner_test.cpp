// The runner of sweep points (sweep/sweep_point.hpp) on this machine, as --scheduler local uses
// it: SIGTERM to the sweep (not to its run) reaches the running point, which checkpoints; the
// point is recorded as interrupted, the series stops there, and --resume continues it to the
// same bits as a point never stopped. A point whose lock another runner holds is not started.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "child_run.hpp"
#include "command_output.hpp"
#include "read_text_file.hpp"
#include "same_run_file.hpp"
#include "small_sweep.hpp"
#include "sweep/point_marker.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(SweepPointRunner, SweepStoppedBySigtermRecordsItsPointInterruptedStopsAndResumesItBitwise) {
  TempDir dir("runner_stop");
  const std::string sweep = write_small_sweep(dir.path, "0.05 0.2").string();
  const fs::path stopped = small_sweep_point(dir.path, "0.05"), other = small_sweep_point(dir.path, "0.2");
  // Stopped in its discharge: run.h5 is there, and the checkpoint beside it is the discharge's.
  int status = 0;
  const pid_t pid = spawn_hopperflow({"sweep", sweep, "--no-analysis"});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_files_while_running(pid, {stopped / "run.h5", stopped / "run.checkpoint.h5"}, status))
      << "the sweep ended (status " << status << ") before the point's first checkpoint";
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << "status " << status;

  const auto marker = hf::read_point_marker(stopped.string());
  ASSERT_TRUE(marker);
  EXPECT_EQ(marker->state, "interrupted");
  EXPECT_EQ(marker->step, "run");
  EXPECT_EQ(marker->exit_code, 130);
  EXPECT_FALSE(fs::exists(other / "run.log")) << "the series went on after the stop";
  const CommandOutput st = command_output(hopperflow_command({"sweep", sweep, "--status", "--no-analysis"}));
  EXPECT_EQ(st.code, 0) << st.out;
  EXPECT_TRUE(has(st.out, "output.checkpoint_interval = 0.05  interrupted run stopped by a signal (exit 130)")) << st.out;
  EXPECT_TRUE(has(st.out, "warning: interrupted at t = ")) << st.out;
  EXPECT_TRUE(has(st.out, "output.checkpoint_interval = 0.2   not started")) << st.out;

  const CommandOutput resumed = command_output(hopperflow_command({"sweep", sweep, "--no-analysis", "--resume"}));
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_TRUE(has(resumed.out, "2 points: 2 finished")) << resumed.out;
  EXPECT_TRUE(has(read_text_file(stopped / "run.log"), "resume: from step ")) << "the point started over";
  expect_same_run_file((stopped / "run.h5").string(), (other / "run.h5").string());
}

TEST(SweepPointRunner, PointHeldByAnotherRunnerIsNotStarted) {
  TempDir dir("runner_busy");
  const std::string sweep = write_small_sweep(dir.path, "0.05 0.2").string();
  const fs::path busy = small_sweep_point(dir.path, "0.2");
  fs::create_directories(busy);
  const auto lock = hf::PointLock::take(busy.string());
  ASSERT_TRUE(lock);
  const CommandOutput series = command_output(hopperflow_command({"sweep", sweep, "--no-analysis"}));
  EXPECT_EQ(series.code, 2) << series.out;
  EXPECT_TRUE(has(series.out, "output.checkpoint_interval = 0.2 is running")) << series.out;
  EXPECT_TRUE(has(series.out, "nothing run")) << series.out;
  const CommandOutput one = command_output(hopperflow_command({"sweep", sweep, "--point", "0.2", "--no-analysis"}));
  EXPECT_EQ(one.code, 75) << one.out;
  EXPECT_TRUE(has(one.out, "is being run by another runner")) << one.out;
  EXPECT_FALSE(fs::exists(busy / "run.log"));
  EXPECT_FALSE(fs::exists(busy / "point.state"));
  EXPECT_FALSE(fs::exists(small_sweep_point(dir.path, "0.05")));
}

TEST(SweepPointRunner, PointWhoseRunRefusesItsInputsIsRecordedFailedAndItsFilesKept) {
  TempDir dir("runner_refused");
  const std::string sweep = write_small_sweep(dir.path, "0.05 0.2").string();
  const fs::path point = small_sweep_point(dir.path, "0.05");
  fs::create_directories(point);
  std::ofstream(point / "run.h5") << "earlier run";
  // As a Slurm task would find it when the point's run.h5 appeared after the submission.
  const CommandOutput r = command_output(hopperflow_command({"sweep", sweep, "--point", "0.05", "--no-analysis"}));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, "exists and is not overwritten")) << r.out;
  EXPECT_EQ(read_text_file(point / "run.h5"), "earlier run");
  const auto marker = hf::read_point_marker(point.string());
  ASSERT_TRUE(marker);
  EXPECT_EQ(marker->state + " " + marker->step + " " + std::to_string(marker->exit_code), "failed run 2");
  const CommandOutput st = command_output(hopperflow_command({"sweep", sweep, "--status", "--only", "0.05"}));
  EXPECT_TRUE(has(st.out, "output.checkpoint_interval = 0.05  failed      run exited 2")) << st.out;
}

}  // namespace
