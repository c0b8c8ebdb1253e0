// A checkpoint damaged on disk after it was written (a flipped bit in its grains, a truncation)
// is refused by name; --resume then continues from the checkpoint it replaced, with a warning, to
// the same bits as an uninterrupted run. With both damaged the resume refuses and changes nothing.
#include <gtest/gtest.h>

#include "child_run.hpp"
#include "flip_bit.hpp"
#include "read_text_file.hpp"
#include "same_run_file.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

#include <filesystem>

#include "io/checkpoint.hpp"
#include "io/io_error.hpp"
#include "sim/run_checkpoint.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

void cut_in_half(const std::string& path) { fs::resize_file(path, fs::file_size(path) / 2); }

TEST(RunDamagedCheckpoint, AFlippedBitIsRefusedAndTheResumeFallsBackToThePreviousCheckpointBitwise) {
  TempDir dir("damaged");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  write_config(dir.path / "run.ini", dir.path / "grains.csv", 0.5);
  const std::string ini = (dir.path / "run.ini").string();
  ASSERT_EQ(run_binary({"run", ini, "--out", (dir.path / "a").string()}), 0);

  // A finished run keeps its last two checkpoints (t = 0.4 and 0.3): a resume replays from the
  // newer, as after a kill between it and the end.
  const fs::path b = dir.path / "b";
  ASSERT_EQ(run_binary({"run", ini, "--out", b.string()}), 0);
  const std::string newest = (b / "run.checkpoint.h5").string(), previous = previous_checkpoint_path(newest);
  ASSERT_TRUE(fs::exists(previous));
  const std::uint64_t previous_step = read_run_checkpoint(previous).step;
  EXPECT_LT(previous_step, read_run_checkpoint(newest).step);

  flip_a_bit_of_dataset(newest, "/particles/position");
  try {
    read_run_checkpoint(newest);
    ADD_FAILURE() << "a checkpoint with a flipped position bit was loaded";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(newest + ": damaged"), std::string::npos) << e.what();
  }
  ASSERT_EQ(run_binary({"run", ini, "--out", b.string(), "--resume"}), 0);
  const std::string log = read_text_file(b / "run.log");
  EXPECT_NE(log.find("resuming from the previous checkpoint " + previous + " (step " + std::to_string(previous_step)),
            std::string::npos)
      << log;
  expect_same_run_file((dir.path / "a" / "run.h5").string(), (b / "run.h5").string());
}

TEST(RunDamagedCheckpoint, BothCheckpointsDamagedRefusesTheResumeNamingBothAndChangesNothing) {
  TempDir dir("both_damaged");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  write_config(dir.path / "run.ini", dir.path / "grains.csv", 0.5);
  const std::string ini = (dir.path / "run.ini").string();
  const fs::path b = dir.path / "b";
  ASSERT_EQ(run_binary({"run", ini, "--out", b.string()}), 0);
  const std::string newest = (b / "run.checkpoint.h5").string(), previous = previous_checkpoint_path(newest);
  cut_in_half(newest);
  flip_a_bit_of_dataset(previous, "/particles/position");
  const std::string run_before = read_text_file(b / "run.h5");
  const std::string log_before = read_text_file(b / "run.log");

  EXPECT_NE(run_binary({"run", ini, "--out", b.string(), "--resume"}), 0);
  EXPECT_EQ(read_text_file(b / "run.h5"), run_before) << "the refused resume changed run.h5";
  const std::string log = read_text_file(b / "run.log");
  ASSERT_GE(log.size(), log_before.size());
  const std::string said = log.substr(log_before.size());
  EXPECT_NE(said.find(newest), std::string::npos) << said;
  EXPECT_NE(said.find(previous + ": damaged"), std::string::npos) << said;
}

}  // namespace
}  // namespace hf
