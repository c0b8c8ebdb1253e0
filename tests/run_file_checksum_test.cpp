// run.h5's raw data carries checksums (HDF5 checksums only metadata): every frame dataset the
// checksum of its values (as /grains/diameter), every row of the in-situ record and every record
// of the discharge its own. One bit flipped in a frame's positions or coordination, in the
// diameters, in a row of either record or in a row's checksum is refused by `hopperflow analyze`
// with a message naming the file and what is damaged; the sound file analyses as before.
// Attributes live in object headers, which HDF5 checksums in today's files (format 1.8): a bit
// flipped in a config value or the record's field list is refused by HDF5's check. Files of
// session 10's format (version-1 headers, no HDF5 checksum; the fuzz seeds of that format) carry
// one checksum of all the attributes of /config and of /eulerian, verified by this code.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "analysis_settings.hpp"
#include "analyzer.hpp"
#include "child_run.hpp"
#include "flip_bit.hpp"
#include "hdf5_util.hpp"
#include "io/io_error.hpp"
#include "io/run_file.hpp"
#include "run_file.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

namespace hf {
namespace {

// Session 10's format: version-1 object headers and this code's checksum of the attributes.
std::string version_1_headers(const std::string& seed) {
  return (std::filesystem::path(HOPPERFLOW_SOURCE_DIR) / "fuzz/corpus/run_file_version_1_headers" / seed)
      .string();
}
constexpr const char* kHeaderChecksumFailed = "is damaged: HDF5 cannot open it (unable to open group (incorrect metadata checksum";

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

// A copy of `run_h5` damaged by `flip` (given the copy's path); what `analyze` says of it.
template <class Flip>
std::string refusal_of_a_copy(const std::string& run_h5, Flip&& flip) {
  TempDir copy("run_checksum_copy");
  const std::string damaged = (copy.path / "run.h5").string();
  std::filesystem::copy_file(run_h5, damaged);
  flip(damaged);
  return refusal(damaged);
}

// The times of a record (/eulerian or /discharge), after checking it has a checksum per row.
std::vector<double> record_times(const std::string& run_h5, const std::string& group) {
  const analysis::H5Id f = analysis::open_file_read(run_h5);
  std::vector<double> time = analysis::read_doubles(f, group + "/time");
  EXPECT_EQ(analysis::read_uint64(f, group + "/checksum").size(), time.size());
  EXPECT_GE(time.size(), 20u);
  return time;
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
  for (const std::string& object :
       {"/frames/" + frame + "/position", "/frames/" + frame + "/coordination", std::string("/grains/diameter")}) {
    std::string damaged;
    const std::string message = refusal_of_a_copy(run_h5, [&](const std::string& copy) {
      damaged = copy;
      flip_a_bit_of_dataset(copy, object);
    });
    EXPECT_NE(message.find(damaged + ": " + object + " is damaged: its values sum to "), std::string::npos) << message;
  }
}

TEST(RunFileChecksum, AFlippedBitInARowOfTheInSituRecordItsChecksumOrItsAttributesIsRefused) {
  TempDir dir("run_checksum_eulerian");
  const std::string run_h5 = run_tiny_hopper(dir, "eulerian", "eulerian = on\n");
  ASSERT_EQ(refusal(run_h5), "") << "the sound file";
  const std::vector<double> time = record_times(run_h5, "/eulerian");
  const hsize_t row = time.size() / 2;
  for (const std::string dataset : {"/eulerian/surface", "/eulerian/checksum"}) {
    const std::string message = refusal_of_a_copy(run_h5, [&](const std::string& copy) {
      flip_a_bit_of_chunk(copy, dataset, row, 2);  // a row is a chunk of its own
    });
    EXPECT_NE(message.find(": /eulerian: the row at t = " + std::to_string(time[row]) + " is damaged"),
              std::string::npos)
        << dataset << ": " << message;
  }
  // Its attributes (the field list, the sampling settings), in its header: HDF5's checksum. (The
  // checksum of them all that session 10's files carry is verified by the same code as /config's,
  // tested below on a file of that format.)
  std::string fields;
  {
    const analysis::H5Id f = analysis::open_file_read(run_h5);
    fields = analysis::read_attributes_as_text(analysis::open_group(f, "/eulerian")).at("series_fields");
  }
  ASSERT_NE(fields.find(','), std::string::npos) << fields;  // joined by commas: no link name holds it
  std::string damaged;
  const std::string message = refusal_of_a_copy(run_h5, [&](const std::string& copy) {
    damaged = copy;
    flip_a_bit_of_text(copy, fields, fields.size() / 2);
  });
  EXPECT_NE(message.find(damaged + ": HDF5 cannot look up /eulerian/time (unable to get link info (incorrect metadata "
                                   "checksum after all read attempts)): the file is damaged"),
            std::string::npos)
      << message;
}

// The record's points (/eulerian/axis_z, grid/...) carry no checksum: the reader rebuilds them
// from the settings, the hopper and the axis' last point, and compares. A last point the run
// cannot have written is refused before it sizes anything (found by fuzz/run_contents_fuzz.cpp:
// an infinite one was cast to a count).
TEST(RunFileChecksum, AnInSituAxisWhoseTopIsOutsideTheHopperIsRefusedNamingTheDataset) {
  TempDir dir("run_checksum_axis");
  const std::string run_h5 = run_tiny_hopper(dir, "eulerian", "eulerian = on\n");
  ASSERT_EQ(refusal(run_h5), "") << "the sound file";
  std::size_t last = 0;
  {
    const analysis::H5Id f = analysis::open_file_read(run_h5);
    const std::vector<double> axis_z = analysis::read_doubles(f, "/eulerian/axis_z");
    ASSERT_GE(axis_z.size(), 2u);
    ASSERT_GT(axis_z.back(), 2.0) << "so that the flips below multiply it";
    last = axis_z.size() - 1;
  }
  const std::string expected = ": /eulerian/axis_z is damaged: its last point z = ";
  // One bit of the top byte (sign and exponent): x 2^32 (a count a long holds, and far more
  // memory than the machine has), x 2^512 (beyond a long), the sign.
  for (const char mask : {'\x02', '\x20', '\x80'}) {
    std::string damaged;
    const std::string message = refusal_of_a_copy(run_h5, [&](const std::string& copy) {
      damaged = copy;
      flip_a_bit_of_dataset(copy, "/eulerian/axis_z", 8 * last + 7, mask);
    });
    EXPECT_EQ(message.find(damaged + expected), 0u) << "mask " << int(mask) << ": " << message;
  }
  for (const double top : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    const std::string message = refusal_of_a_copy(run_h5, [&](const std::string& copy) {
      const analysis::H5Id f(H5Fopen(copy.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, copy);
      const analysis::H5Id d(H5Dopen2(f, "/eulerian/axis_z", H5P_DEFAULT), H5Dclose, "axis_z");
      std::vector<double> axis_z = analysis::read_doubles(f, "/eulerian/axis_z");
      axis_z.back() = top;
      ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, axis_z.data()), 0);
    });
    EXPECT_NE(message.find(expected + (std::isnan(top) ? "nan" : "inf") + " D is not on the hopper's axis [0, "),
              std::string::npos)
        << message;
  }
}

TEST(RunFileChecksum, AFlippedBitInARecordOfTheDischargeOrInItsChecksumIsRefused) {
  TempDir dir("run_checksum_discharge");
  const std::string run_h5 = run_tiny_hopper(dir, "frames", "");
  ASSERT_EQ(refusal(run_h5), "") << "the sound file";
  const std::vector<double> time = record_times(run_h5, "/discharge");
  const std::size_t record = time.size() / 2;
  for (const std::string dataset : {"/discharge/mass_passed", "/discharge/checksum"}) {
    const std::string message = refusal_of_a_copy(run_h5, [&](const std::string& copy) {
      flip_a_bit_of_chunk(copy, dataset, 0, 8 * record + 2);  // 8-byte values, all in the first chunk
    });
    EXPECT_NE(message.find(": /discharge: the record at t = " + std::to_string(time[record]) + " is damaged"),
              std::string::npos)
        << dataset << ": " << message;
  }
}

// Found by fuzzing run_file (session 18): the index of /discharge/mass_passed says its one chunk
// holds 0 bytes. The index has no checksum, and HDF5 1.10 read that chunk into a buffer of the
// stated size, overrunning it (AddressSanitizer: heap-buffer-overflow in H5VM_memcpyvv under
// H5Dread). The size is now checked against the chunk's shape before any read.
TEST(RunFileChecksum, AChunkWhoseIndexedSizeIsNotItsShapesIsRefusedBeforeHdf5ReadsIt) {
  const std::string found = (std::filesystem::path(HOPPERFLOW_SOURCE_DIR) /
                             "fuzz/findings/run_file_discharge_chunk_of_size_0.h5").string();
  TempDir dir("run_checksum_chunk_size");
  const std::string copy = (dir.path / "run.h5").string();
  std::filesystem::copy_file(found, copy);
  const std::string message = refusal(copy);
  EXPECT_NE(message.find(copy + ": /discharge/mass_passed is damaged: its chunk at row 0 holds 0 bytes, where its shape needs 4096"),
            std::string::npos)
      << message;
}

TEST(RunFileChecksum, AFlippedBitInAConfigValueIsRefusedAndProvenanceAddedOnResumeKeepsConfigSound) {
  TempDir dir("run_checksum_config");
  const std::string run_h5 = run_tiny_hopper(dir, "config", "");
  ASSERT_EQ(refusal(run_h5), "") << "the sound file";
  EXPECT_EQ(analysis::RunFile(run_h5).config().count("checksum"), 0u) << "the checksum is not a config value";

  // The grains' path, a value of sample.source and nowhere else in the file.
  const std::string source = (dir.path / "grains.csv").string();
  ASSERT_EQ(RunFileReader(run_h5).config().at("sample.source"), source);
  // Refused by HDF5 (the checksum of /config's header), or in a file of session 10's format (the
  // value "c4224fa-dirty" of its `version`) by this code's checksum of the attributes.
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> cases = {
      {run_h5, source, "opening group /config: unable to open group (incorrect metadata checksum",
       std::string("/config ") + kHeaderChecksumFailed},
      {version_1_headers("tiny_run_frames_sealed_config.h5"), "c4224fa-dirty",
       "/config is damaged: its attributes sum to ", "/config is damaged: its attributes sum to "}};
  for (const auto& [file, text, simulator_says, analysis_says] : cases) {
    std::string damaged;
    const std::string message = refusal_of_a_copy(file, [&, &text = text, &simulator_says = simulator_says](
                                                             const std::string& copy) {
      damaged = copy;
      flip_a_bit_of_text(copy, text, text.size() - 3);
      try {
        RunFileReader(copy).config();
        ADD_FAILURE() << "the simulator's reader took the damaged /config of " << file;
      } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(copy + ": " + simulator_says), std::string::npos) << e.what();
      }
    });
    EXPECT_NE(message.find(damaged + ": " + analysis_says), std::string::npos) << message;
  }

  // A resume appends its provenance to /config and seals it again.
  {
    RunFileWriter resumed = RunFileWriter::reopen_for_resume(run_h5, 0.4);
    resumed.append_provenance("resume.from_time", "0.4");
    resumed.close();
  }
  EXPECT_EQ(RunFileReader(run_h5).config().at("resume.from_time"), "0.4");
  EXPECT_EQ(refusal(run_h5), "") << "the resumed file";
}

}  // namespace
}  // namespace hf
