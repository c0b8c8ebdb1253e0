// A run whose disk fills up (tests/preload/full_disk.c: writes under the run's folder fail with
// ENOSPC past a byte budget, as on a full file system) stops with a message that says so, exits
// non-zero and keeps a sound last checkpoint; once there is room, --resume ends in the same bits
// as a run that never lacked space. The budgets put the failure in the run file's creation, in
// its frames' flushes, and (counting the checkpoints' bytes alone) in the second checkpoint, of
// the discharge or, in a run that fills its hopper, of the fill.
#include <gtest/gtest.h>

#include "child_run.hpp"
#include "command_output.hpp"
#include "same_run_file.hpp"
#include "small_sweep.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

#include <cstdlib>
#include <iostream>
#include <filesystem>

#include "io/checkpoint.hpp"
#include "sim/run_checkpoint.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

// `hopperflow ARGS --quiet` on a disk with `bytes` of room under `dir`. Its messages come back
// from its stderr: run.log lies on the full disk too.
// Only files whose path contains `files` count, when it is given.
CommandOutput run_on_a_full_disk(const std::vector<std::string>& args, const fs::path& dir, std::uintmax_t bytes,
                                 const std::string& files = "") {
  std::string env = "HF_DISK_DIR='" + dir.string() + "' HF_DISK_BYTES_LEFT=" + std::to_string(bytes) +
                    " LD_PRELOAD='" HOPPERFLOW_FULL_DISK_PRELOAD "' ";
  if (!files.empty()) env += "HF_DISK_FILES='" + files + "' ";
  return command_output(env + hopperflow_command(args) + " --quiet");
}

TEST(RunFullDisk, StopsSayingSoKeepsItsCheckpointAndResumesOnceThereIsRoomToTheSameBits) {
  TempDir dir("full_disk");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  write_config(dir.path / "run.ini", dir.path / "grains.csv", 0.5);
  const std::string ini = (dir.path / "run.ini").string();
  const fs::path whole = dir.path / "whole";
  ASSERT_EQ(run_binary({"run", ini, "--out", whole.string()}), 0);
  const double run_size = static_cast<double>(fs::file_size(whole / "run.h5"));
  const double checkpoint_size = static_cast<double>(fs::file_size(whole / "run.checkpoint.h5"));

  struct Room {
    double bytes;
    std::string files;
  };
  const std::vector<Room> rooms = {{0.02 * run_size, ""},
                                   {0.3 * run_size, ""},
                                   {0.6 * run_size, ""},
                                   {0.9 * run_size, ""},
                                   {1.5 * checkpoint_size, ".checkpoint."}};
  for (std::size_t k = 0; k < rooms.size(); ++k) {
    const auto room = static_cast<std::uintmax_t>(rooms[k].bytes);
    SCOPED_TRACE("disk full after " + std::to_string(room) + " bytes of " +
                 (rooms[k].files.empty() ? "any file" : "the checkpoints"));
    const fs::path out = dir.path / ("full_" + std::to_string(k));
    fs::create_directories(out);
    const CommandOutput full = run_on_a_full_disk({"run", ini, "--out", out.string()}, out, room, rooms[k].files);
    EXPECT_EQ(full.code, 2) << full.out;
    std::cout << "room " << room << " bytes: " << full.out.substr(0, full.out.find('\n')).substr(0, 160) << "\n";
    EXPECT_NE(full.out.find("No space left on device"), std::string::npos) << full.out;
    EXPECT_NE(full.out.find("the output's disk is full"), std::string::npos) << full.out;
    EXPECT_NE(full.out.find("--resume"), std::string::npos) << full.out;
    const std::string checkpoint = (out / "run.checkpoint.h5").string();
    if (checkpoint_exists(checkpoint)) {
      EXPECT_NO_THROW(read_sound_run_checkpoint(checkpoint));
    }
    for (const auto& e : fs::directory_iterator(out))
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();

    ASSERT_EQ(run_binary({"run", ini, "--out", out.string(), "--resume"}), 0);
    expect_same_run_file((whole / "run.h5").string(), (out / "run.h5").string());
  }
}

TEST(RunFullDisk, InTheFillsSecondCheckpointStopsKeepsTheFirstAndResumesToTheSameBits) {
  TempDir dir("full_disk_fill");
  write_small_sweep(dir.path);  // its base.ini: 300 grains filled into a cone, about 3.3 of fill time
  const std::vector<std::string> run = {"run", (dir.path / "base.ini").string(), "--set",
                                        "output.checkpoint_interval=0.5", "--set", "time.duration=0.6",
                                        "--set", "output.window_end=0.6"};
  auto with = [&run](std::vector<std::string> extra) {
    extra.insert(extra.begin(), run.begin(), run.end());
    return extra;
  };
  const fs::path whole = dir.path / "whole";
  ASSERT_EQ(run_binary(with({"--out", whole.string()})), 0);
  // The fill's first checkpoint (at 0.5 of its 3.3), as a fill stopped unsettled at 0.6 leaves
  // it: room for one and a half of it is more than one fill checkpoint and short of two.
  const fs::path first = dir.path / "first";
  ASSERT_EQ(run_binary(with({"--out", first.string(), "--set", "fill.max_time=0.6"})), 2);
  const auto room = static_cast<std::uintmax_t>(1.5 * static_cast<double>(fs::file_size(first / "run.checkpoint.h5")));
  const fs::path out = dir.path / "full";
  fs::create_directories(out);
  const CommandOutput full = run_on_a_full_disk(with({"--out", out.string()}), out, room, ".checkpoint.");
  EXPECT_EQ(full.code, 2) << full.out;
  EXPECT_NE(full.out.find("No space left on device"), std::string::npos) << full.out;
  EXPECT_NE(full.out.find("the output's disk is full"), std::string::npos) << full.out;
  const RunCheckpoint kept = read_sound_run_checkpoint((out / "run.checkpoint.h5").string());
  EXPECT_EQ(kept.stage, "fill");
  EXPECT_EQ(kept.step, 2500u) << "the first fill checkpoint (0.5 / fill.dt 2e-4) is not the one kept";
  EXPECT_FALSE(fs::exists(out / "run.h5")) << "the discharge never started";
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();

  ASSERT_EQ(run_binary(with({"--out", out.string(), "--resume"})), 0);
  expect_same_run_file((whole / "run.h5").string(), (out / "run.h5").string());
}

}  // namespace
}  // namespace hf
