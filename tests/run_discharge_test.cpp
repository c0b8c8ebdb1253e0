// `hopperflow run` end to end on a tiny hopper packing (no fill): mass accounting
// at every discharge record; a run killed (-9) between checkpoints then resumed, and a
// run stopped by SIGINT at a step no checkpoint is scheduled at then resumed, give the
// same frames, bit for bit, as an uninterrupted run; so does a run file left without any
// checkpoint, which only its own config may start over.
#include <gtest/gtest.h>

#include "child_run.hpp"
#include "same_run_file.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <thread>

#include "io/run_file.hpp"
#include "sim/run_checkpoint.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

TEST(RunDischarge, MassPassedPlusMassInsideIsTheInitialMassAtEveryRecord) {
  TempDir dir("mass");
  const std::size_t n = write_tiny_hopper_grains(dir.path / "grains.csv");
  write_config(dir.path / "run.ini", dir.path / "grains.csv", 1.0);
  ASSERT_EQ(run_binary({"run", (dir.path / "run.ini").string(), "--out", (dir.path / "out").string()}), 0);
  RunFileReader r((dir.path / "out" / "run.h5").string());
  const auto diam = r.grain_diameters();
  ASSERT_EQ(diam.size(), n);
  auto mass = [](double d) { return std::numbers::pi / 6 * d * d * d; };
  double initial = 0;
  for (double d : diam) initial += mass(d);
  const auto dis = r.discharge();
  ASSERT_EQ(dis.time.size(), 101u);  // every 0.01 from 0 to 1
  // Each frame's grains above z = 0 plus the record's mass passed: the initial mass.
  std::size_t checked = 0, removed_seen = 0;
  for (const auto& f : r.frames()) {
    const auto frame = r.frame(f.index);
    std::size_t rec = 0;
    while (rec < dis.time.size() && dis.time[rec] != frame.time) ++rec;
    ASSERT_LT(rec, dis.time.size()) << "no discharge record at frame time " << frame.time;
    double inside = 0, inside_grains = 0;
    for (std::size_t k = 0; k < frame.id.size(); ++k)
      if (frame.position[k].z() >= 0) inside += mass(diam[frame.id[k]]), inside_grains += 1;
    EXPECT_NEAR(dis.mass_passed[rec] + inside, initial, 1e-9 * initial) << "t = " << frame.time;
    EXPECT_EQ(dis.grains_passed[rec] + inside_grains, static_cast<double>(n)) << "t = " << frame.time;
    if (frame.id.size() < n) ++removed_seen;
    ++checked;
  }
  EXPECT_GT(checked, 20u);
  EXPECT_GT(removed_seen, 0u) << "no grain was removed below z = -1: the test did not exercise removal";
  EXPECT_GT(dis.mass_passed.back(), 0.05 * initial);
  for (std::size_t k = 1; k < dis.time.size(); ++k) EXPECT_GE(dis.grains_passed[k] + 1, dis.grains_passed[k - 1]);
}

TEST(RunDischarge, RunKilledBetweenCheckpointsThenResumedGivesTheSameFramesBitwise) {
  TempDir dir("resume");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  const double duration = 1.5, dt = 1e-4;
  write_config(dir.path / "run.ini", dir.path / "grains.csv", duration);
  const std::string ini = (dir.path / "run.ini").string();
  ASSERT_EQ(run_binary({"run", ini, "--out", (dir.path / "a").string()}), 0);

  // (1) A real kill -9 a little after the first checkpoint (t = 0.1), before the end.
  const std::string b_out = (dir.path / "b").string();
  const fs::path ckpt = fs::path(b_out) / "run.checkpoint.h5";
  int status = 0;
  const pid_t pid = spawn_run_until_file({ini, "--out", b_out}, ckpt, status);
  ASSERT_GT(pid, 0) << "the run did not start or ended before its first checkpoint (status " << status << ")";
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the kill came too late: the run had ended by itself (status " << status << ")";
  // It died between a checkpoint and the end: a checkpoint before the end, frames missing.
  const std::uint64_t end = static_cast<std::uint64_t>(std::llround(duration / dt));
  const RunCheckpoint at_kill = read_run_checkpoint(ckpt.string());
  EXPECT_GT(at_kill.step, 0u);
  EXPECT_LT(at_kill.step, end);
  {
    RunFileReader partial(b_out + "/run.h5");
    const auto frames = partial.frames();
    ASSERT_FALSE(frames.empty());
    EXPECT_LT(frames.back().time, duration) << "the killed run had written its last frame";
  }
  ASSERT_EQ(run_binary({"run", ini, "--out", b_out, "--resume"}), 0);
  expect_same_run_file((dir.path / "a" / "run.h5").string(), b_out + "/run.h5");

  // (2) Deterministic: a finished run whose last checkpoint (t = 1.4) is older than its last
  // frames is what a kill between that checkpoint and the end leaves; resume replays from it.
  const std::string c_out = (dir.path / "c").string();
  ASSERT_EQ(run_binary({"run", ini, "--out", c_out}), 0);
  ASSERT_TRUE(fs::exists(fs::path(c_out) / "run.checkpoint.h5"));
  ASSERT_EQ(run_binary({"run", ini, "--out", c_out, "--resume"}), 0);
  expect_same_run_file((dir.path / "a" / "run.h5").string(), c_out + "/run.h5");
}

// The discharge removes the fill's checkpoint when it starts; until its own first checkpoint a
// kill leaves a run file and no checkpoint (found by scripts/kill_campaign.sh). A run file written
// with the same config is then written again from the start, to the same bits; one written with
// another config is refused and left as it was.
TEST(RunDischarge, RunFileWithoutCheckpointStartsOverUnderItsOwnConfigAndIsKeptUnderAnother) {
  TempDir dir("no_ckpt");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  write_config(dir.path / "run.ini", dir.path / "grains.csv", 0.3);
  const std::string ini = (dir.path / "run.ini").string();
  ASSERT_EQ(run_binary({"run", ini, "--out", (dir.path / "a").string()}), 0);
  const std::string b_out = (dir.path / "b").string();
  ASSERT_EQ(run_binary({"run", ini, "--out", b_out, "--set", "time.duration=0.15"}), 0);
  ASSERT_TRUE(fs::remove(fs::path(b_out) / "run.checkpoint.h5"));
  const auto size_before = fs::file_size(fs::path(b_out) / "run.h5");
  EXPECT_EQ(run_binary({"run", ini, "--out", b_out, "--resume"}), 2) << "a run file of another config was taken";
  EXPECT_EQ(fs::file_size(fs::path(b_out) / "run.h5"), size_before);
  EXPECT_FALSE(fs::exists(fs::path(b_out) / "run.checkpoint.h5"));

  const std::string c_out = (dir.path / "c").string();
  ASSERT_EQ(run_binary({"run", ini, "--out", c_out}), 0);
  ASSERT_TRUE(fs::remove(fs::path(c_out) / "run.checkpoint.h5"));
  ASSERT_EQ(run_binary({"run", ini, "--out", c_out, "--resume"}), 0);
  expect_same_run_file((dir.path / "a" / "run.h5").string(), c_out + "/run.h5");
}

// SIGINT makes the run checkpoint where it is and exit 130. Before, that checkpoint rebuilt
// the pair list, a rebuild the uninterrupted run did not make: its frames then differed after
// the next re-ordering or removal. Scheduled checkpoints at t = 0.7 and 1.4 only, so the stop,
// sent just after the first, lands at a step none is scheduled at.
TEST(RunDischarge, RunStoppedBySigintAtAnUnscheduledStepThenResumedGivesTheSameFramesBitwise) {
  TempDir dir("sigint");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  const double duration = 1.5, dt = 1e-4, checkpoint_interval = 0.7;
  write_config(dir.path / "run.ini", dir.path / "grains.csv", duration, checkpoint_interval);
  const std::string ini = (dir.path / "run.ini").string();
  ASSERT_EQ(run_binary({"run", ini, "--out", (dir.path / "a").string()}), 0);

  const std::string b_out = (dir.path / "b").string();
  const fs::path ckpt = fs::path(b_out) / "run.checkpoint.h5";
  int status = 0;
  const pid_t pid = spawn_run_until_file({ini, "--out", b_out}, ckpt, status);
  ASSERT_GT(pid, 0) << "the run did not start or ended before its first checkpoint (status " << status << ")";
  ASSERT_EQ(kill(pid, SIGINT), 0);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130)
      << "the run did not stop on SIGINT with status 130 (status " << status << ")";
  const std::uint64_t end = static_cast<std::uint64_t>(std::llround(duration / dt));
  const std::uint64_t every = static_cast<std::uint64_t>(std::llround(checkpoint_interval / dt));
  const RunCheckpoint at_stop = read_run_checkpoint(ckpt.string());
  ASSERT_GT(at_stop.step, every) << "the checkpoint is the scheduled one, not the stop's";
  ASSERT_LT(at_stop.step, end);
  ASSERT_NE(at_stop.step % every, 0u) << "the stop landed on a scheduled checkpoint step";
  {
    RunFileReader partial(b_out + "/run.h5");
    EXPECT_LT(partial.frames().back().time, duration);
  }
  ASSERT_EQ(run_binary({"run", ini, "--out", b_out, "--resume"}), 0);
  expect_same_run_file((dir.path / "a" / "run.h5").string(), b_out + "/run.h5");
}

}  // namespace
}  // namespace hf
