// run.h5's raw data carries checksums (HDF5 checksums only metadata): every frame dataset the
// checksum of its values (as /grains/diameter), every row of the in-situ record and every record
// of the discharge its own. One bit flipped in a frame's positions or coordination, in the
// diameters, in a row of either record or in a row's checksum is refused by `hopperflow analyze`
// with a message naming the file and what is damaged; the sound file analyses as before.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <string>

#include "analysis_settings.hpp"
#include "analyzer.hpp"
#include "child_run.hpp"
#include "flip_bit.hpp"
#include "hdf5_util.hpp"
#include "run_file.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

namespace hf {
namespace {

// One bit of byte `byte` of the chunk at `coord` of a chunked dataset, unfiltered or not.
void flip_a_bit_of_chunk(const std::string& path, const std::string& dataset, hsize_t coord, std::size_t byte) {
  haddr_t at = HADDR_UNDEF;
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0) << path;
    const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0) << path << ": " << dataset;
    const hsize_t offset[1] = {coord};
    unsigned mask = 0;
    hsize_t size = 0;
    ASSERT_GE(H5Dget_chunk_info_by_coord(d, offset, &mask, &at, &size), 0) << dataset << " chunk " << coord;
    ASSERT_LT(byte, size) << dataset << " chunk " << coord;
    H5Dclose(d);
    H5Fclose(f);
  }
  ASSERT_NE(at, HADDR_UNDEF) << path << ": " << dataset << " chunk " << coord << " is not stored";
  std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(at + byte));
  char value = 0;
  io.get(value);
  io.seekp(static_cast<std::streamoff>(at + byte));
  io.put(static_cast<char>(value ^ 0x04));
}

analysis::AnalysisSettings tiny_hopper_settings() {
  analysis::AnalysisSettings s;
  s.probe_z = 4;
  s.body_margin = 1;
  s.discharge_fit_start = 0.1;
  s.threads = 1;
  return s;
}

std::string refusal(const std::string& run_h5) {
  try {
    analysis::analyze_run(run_h5, tiny_hopper_settings());
  } catch (const analysis::FileError& e) {
    return e.what();
  }
  return "";
}

std::string run_tiny_hopper(const TempDir& dir, const std::string& name, const std::string& output_extra) {
  write_tiny_hopper_grains(dir.path / "grains.csv");
  write_config(dir.path / (name + ".ini"), dir.path / "grains.csv", 0.45, 1, output_extra);
  EXPECT_EQ(run_binary({"run", (dir.path / (name + ".ini")).string(), "--out", (dir.path / name).string()}), 0);
  return (dir.path / name / "run.h5").string();
}

TEST(RunFileChecksum, AFlippedBitInAFrameOrInTheDiametersIsRefusedNamingTheFileAndTheDataset) {
  TempDir dir("run_checksum_frames");
  const std::string run_h5 = run_tiny_hopper(dir, "frames", "");
  std::string frame;
  {
    analysis::RunFile run(run_h5);
    ASSERT_GE(run.frames().size(), 20u);
    frame = run.frames()[run.frames().size() / 2].name;
  }
  ASSERT_EQ(refusal(run_h5), "") << "the sound file";
  for (const std::string object :
       {"/frames/" + frame + "/position", "/frames/" + frame + "/coordination", std::string("/grains/diameter")}) {
    SCOPED_TRACE(object);
    TempDir copy("run_checksum_frames_copy");
    const std::string damaged = (copy.path / "run.h5").string();
    std::filesystem::copy_file(run_h5, damaged);
    flip_a_bit_of_dataset(damaged, object);
    const std::string message = refusal(damaged);
    EXPECT_NE(message.find(damaged + ": " + object + " is damaged: its values sum to "), std::string::npos) << message;
  }
}

TEST(RunFileChecksum, AFlippedBitInARowOfTheInSituRecordOrInItsChecksumIsRefused) {
  TempDir dir("run_checksum_eulerian");
  const std::string run_h5 = run_tiny_hopper(dir, "eulerian", "eulerian = on\n");
  ASSERT_EQ(refusal(run_h5), "") << "the sound file";
  std::vector<double> time;
  {
    const analysis::H5Id f = analysis::open_file_read(run_h5);
    time = analysis::read_doubles(f, "/eulerian/time");
    ASSERT_EQ(analysis::read_uint64(f, "/eulerian/checksum").size(), time.size());
  }
  ASSERT_GE(time.size(), 20u);
  const hsize_t row = time.size() / 2;
  for (const std::string dataset : {"/eulerian/surface", "/eulerian/checksum"}) {
    SCOPED_TRACE(dataset);
    TempDir copy("run_checksum_eulerian_copy");
    const std::string damaged = (copy.path / "run.h5").string();
    std::filesystem::copy_file(run_h5, damaged);
    flip_a_bit_of_chunk(damaged, dataset, row, 2);  // a row is a chunk of its own
    const std::string message = refusal(damaged);
    EXPECT_NE(message.find(damaged + ": /eulerian: the row at t = " + std::to_string(time[row]) + " is damaged"),
              std::string::npos)
        << message;
  }
}

TEST(RunFileChecksum, AFlippedBitInARecordOfTheDischargeOrInItsChecksumIsRefused) {
  TempDir dir("run_checksum_discharge");
  const std::string run_h5 = run_tiny_hopper(dir, "frames", "");
  ASSERT_EQ(refusal(run_h5), "") << "the sound file";
  std::vector<double> time;
  {
    const analysis::H5Id f = analysis::open_file_read(run_h5);
    time = analysis::read_doubles(f, "/discharge/time");
    ASSERT_EQ(analysis::read_uint64(f, "/discharge/checksum").size(), time.size());
  }
  ASSERT_GE(time.size(), 20u);
  const std::size_t record = time.size() / 2;
  for (const std::string dataset : {"/discharge/mass_passed", "/discharge/checksum"}) {
    SCOPED_TRACE(dataset);
    TempDir copy("run_checksum_discharge_copy");
    const std::string damaged = (copy.path / "run.h5").string();
    std::filesystem::copy_file(run_h5, damaged);
    flip_a_bit_of_chunk(damaged, dataset, 0, 8 * record + 2);  // 8-byte values, one chunk
    const std::string message = refusal(damaged);
    EXPECT_NE(message.find(damaged + ": /discharge: the record at t = " + std::to_string(time[record]) + " is damaged"),
              std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace hf
