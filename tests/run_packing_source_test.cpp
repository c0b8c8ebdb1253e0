// sample.source = PACKING.h5 (the layout of fill.h5): a packing file gives back its grains bit for
// bit whatever its key, and a run from it is the run from the same grains as a CSV, frame for frame;
// frame_to_packing turns a run's float64 frame into such a file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "child_run.hpp"
#include "flip_bit.hpp"
#include "io/grain_csv.hpp"
#include "io/io_error.hpp"
#include "io/run_file.hpp"
#include "same_run_file.hpp"
#include "sim/fill_state.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

TEST(PackingFile, GivesBackItsGrainsBitForBitWhateverItsKey) {
  TempDir dir("packing");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  const Particles grains = read_grain_csv((dir.path / "grains.csv").string());
  Particles moving = grains;
  for (std::size_t k = 0; k < moving.size(); ++k) {
    moving.velocity[k] = Vec3(0.1 * k, -0.3, 1.0 / 3.0);
    moving.angular_velocity[k] = Vec3(1.0 / 7.0, 2.5, -0.01 * k);
  }
  const std::string path = dir.file("p.h5");
  hf::write_packing(path, moving, {{"fill.key", "0123"}, {"origin.note", "test"}}, 1.0);
  const FillState back = read_packing(path, 1.0);
  ASSERT_EQ(back.grains.size(), moving.size());
  for (std::size_t k = 0; k < moving.size(); ++k) {
    EXPECT_EQ(back.grains.position[k], moving.position[k]) << k;
    EXPECT_EQ(back.grains.velocity[k], moving.velocity[k]) << k;
    EXPECT_EQ(back.grains.angular_velocity[k], moving.angular_velocity[k]) << k;
    EXPECT_EQ(back.grains.radius[k], moving.radius[k]) << k;
    EXPECT_EQ(back.grains.id[k], k);
  }
  EXPECT_EQ(back.info.at("origin.note"), "test");
  EXPECT_EQ(back.info.at("fill.key"), "0123");
  EXPECT_FALSE(read_fill_state(path, "another key", 1.0).has_value());  // a fill is reused only under its key
}

// fill.h5 carries a checksum of what it holds: a flipped bit is refused by name. A packing without
// one (written by another program) is read as it is.
TEST(PackingFile, AFlippedBitIsRefusedAndAPackingWithoutChecksumIsRead) {
  TempDir dir("packing_damage");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  const Particles grains = read_grain_csv((dir.path / "grains.csv").string());
  const std::string damaged = dir.file("damaged.h5"), foreign = dir.file("foreign.h5");
  hf::write_packing(damaged, grains, {{"fill.key", "0123"}}, 1.0);
  flip_a_bit_of_dataset(damaged, "/grains/position");
  try {
    read_packing(damaged, 1.0);
    ADD_FAILURE() << "a packing with a flipped bit was loaded";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(damaged + ": damaged"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_fill_state(damaged, "0123", 1.0), IoError);

  hf::write_packing(foreign, grains, {}, 1.0);
  {
    const hid_t f = H5Fopen(foreign.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    EXPECT_GE(H5Adelete(f, "content_checksum"), 0);
    H5Fclose(f);
  }
  EXPECT_EQ(read_packing(foreign, 1.0).grains.position, grains.position);
}

TEST(PackingFile, RunFromItIsTheRunFromTheSameGrainsAsCsv) {
  TempDir dir("packing_run");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  // The tiny hopper's grains after 0.25 time units of discharge, taken from a float64 frame.
  write_config(dir.path / "a.ini", dir.path / "grains.csv", 0.25);
  ASSERT_EQ(run_binary({"run", (dir.path / "a.ini").string(), "--out", (dir.path / "a").string()}), 0);
  const std::string tool = fs::path(HOPPERFLOW_BINARY).parent_path() / "analysis" / "hopperflow_frame_to_packing";
  const std::string packing = dir.file("t025.h5");
  ASSERT_EQ(std::system((tool + " " + (dir.path / "a" / "run.h5").string() + " --time 0.25 --out " + packing +
                         " > /dev/null").c_str()),
            0);
  EXPECT_NE(std::system((tool + " " + (dir.path / "a" / "run.h5").string() + " --time 0.25 --out " + packing +
                         " > /dev/null 2>&1").c_str()),
            0)
      << "an existing packing was overwritten";
  // The same state as a CSV (full precision, so the same doubles).
  write_grain_csv(dir.file("t025.csv"), read_packing(packing, 1.0).grains);
  write_config(dir.path / "from_packing.ini", packing, 0.3);
  write_config(dir.path / "from_csv.ini", dir.file("t025.csv"), 0.3);
  ASSERT_EQ(run_binary({"run", (dir.path / "from_packing.ini").string(), "--out", (dir.path / "p").string()}), 0);
  ASSERT_EQ(run_binary({"run", (dir.path / "from_csv.ini").string(), "--out", (dir.path / "c").string()}), 0);
  expect_same_run_file((dir.path / "p" / "run.h5").string(), (dir.path / "c" / "run.h5").string());
  RunFileReader p((dir.path / "p" / "run.h5").string());
  EXPECT_EQ(p.config().at("packing.origin.time"), "0.250000");
}

}  // namespace
}  // namespace hf
