// Contract of the grain CSV (sample.source = PATH.csv): x,y,z,vx,vy,vz,wx,wy,wz,diameter.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/grain_csv.hpp"
#include "io/io_error.hpp"

namespace {
namespace fs = std::filesystem;

fs::path temp_path(const std::string& tag) {
  static int counter = 0;
  return fs::temp_directory_path() /
         ("hf_grain_csv_" + tag + "_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".csv");
}

struct TempCsv {
  fs::path path;
  explicit TempCsv(const std::string& text) : path(temp_path("in")) { std::ofstream(path) << text; }
  ~TempCsv() { fs::remove(path); }
};

std::string error_of(const std::string& text) {
  TempCsv f(text);
  try {
    hf::read_grain_csv(f.path.string());
  } catch (const hf::IoError& e) {
    std::string m = e.what();
    const std::string prefix = "grain CSV " + f.path.string() + ":";
    EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;  // every message names the file first
    return m.substr(prefix.size());
  }
  return "";
}

TEST(GrainCsv, ReadsFieldsInOrderWithHeaderBlankLinesAndCrlf) {
  TempCsv f("x,y,z,vx,vy,vz,wx,wy,wz,diameter\r\n\n1,2,3,4,5,6,7,8,9,0.5\r\n  \n -1e-3 , 0,0, 0,0,0, 0,0,0, 2\n");
  const auto p = hf::read_grain_csv(f.path.string(), 3.0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.position[0], hf::Vec3(1, 2, 3));
  EXPECT_EQ(p.velocity[0], hf::Vec3(4, 5, 6));
  EXPECT_EQ(p.angular_velocity[0], hf::Vec3(7, 8, 9));
  EXPECT_EQ(p.radius[0], 0.25);
  EXPECT_EQ(p.position[1], hf::Vec3(-1e-3, 0, 0));
  EXPECT_EQ(p.radius[1], 1.0);
  // Mass from the density parameter: 3 * pi d^3 / 6.
  EXPECT_DOUBLE_EQ(p.mass[1], 3.0 * std::numbers::pi * 8.0 / 6.0);
  EXPECT_EQ(p.id[0], 0u);
  EXPECT_EQ(p.id[1], 1u);
  EXPECT_EQ(p.next_id, 2u);
}

TEST(GrainCsv, HeaderIsOptional) {
  TempCsv f("0,0,0,0,0,0,0,0,0,1\n");
  EXPECT_EQ(hf::read_grain_csv(f.path.string()).size(), 1u);
}

TEST(GrainCsv, ErrorsNameLineAndField) {
  EXPECT_EQ(error_of("x,y,z,vx,vy,vz,wx,wy,wz,diameter\n0,0,0,0,0,0,0,0,0,1\n0,0,abc,0,0,0,0,0,0,1\n"),
            "3: field 3 (z) = 'abc': not a finite number");
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,0,1\n0,0,0,0,0,0,0,0,0\n"),
            "2: only 9 fields, expected 10 fields x,y,z,vx,vy,vz,wx,wy,wz,diameter");
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,0,1,7\n"), "1: more than 10 fields x,y,z,vx,vy,vz,wx,wy,wz,diameter");
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,0,0\n"), "1: field 10 (diameter) = '0': must be > 0");
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,0,-1\n"), "1: field 10 (diameter) = '-1': must be > 0");
  EXPECT_EQ(error_of("0,0,0,nan,0,0,0,0,0,1\n"), "1: field 4 (vx) = 'nan': not a finite number");
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,1x,1\n"), "1: field 9 (wz) = '1x': not a finite number");
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,,1\n"), "1: field 9 (wz) = '': not a finite number");
  // Only the first record line may be a header.
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,0,1\nx,y,z,vx,vy,vz,wx,wy,wz,diameter\n"),
            "2: field 1 (x) = 'x': not a finite number");
}

// The round-trip check of fuzz/grain_csv_fuzz.cpp: the smallest double was accepted as a diameter,
// and write_grain_csv wrote its radius back as a diameter of 0.
TEST(GrainCsv, DiameterWhoseRadiusRoundsToZeroIsRefused) {
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,0,5e-324\n"),
            "1: field 10 (diameter) = '5e-324': its radius (half of it) rounds to 0; accepted: at least 1e-323");
  EXPECT_EQ(error_of("0,0,0,0,0,0,0,0,0,1e-323\n"), "");
}

TEST(GrainCsv, MissingFileIsAnError) {
  EXPECT_THROW(hf::read_grain_csv("/nonexistent/grains.csv"), hf::IoError);
}

TEST(GrainCsv, WriteThenReadIsBitExactInIdOrder) {
  hf::Particles p;
  p.add(hf::Vec3(0.1, -2.0 / 3.0, 1e-300), 1.0 / 3.0, 1.0, hf::Vec3(std::numbers::pi, 0, -1e17), hf::Vec3(1, 2, 3));
  p.add(hf::Vec3(5, 6, 7), 1.2345678901234567, 1.0, hf::Vec3::Zero(), hf::Vec3(-0.0, 4e-9, 0));
  p.add(hf::Vec3(-1, -1, -1), 0.7, 1.0);
  // Storage order differs from id order after a re-ordering; the file is in id order.
  p.permute({2, 0, 1});
  const auto path = temp_path("out");
  hf::write_grain_csv(path.string(), p);
  const auto q = hf::read_grain_csv(path.string());
  fs::remove(path);
  ASSERT_EQ(q.size(), 3u);
  for (std::size_t slot = 0; slot < p.size(); ++slot) {
    const std::size_t k = p.id[slot];  // read back with ids 0..N-1 in id order
    EXPECT_EQ(q.id[k], k);
    EXPECT_EQ(q.position[k], p.position[slot]);
    EXPECT_EQ(q.velocity[k], p.velocity[slot]);
    EXPECT_EQ(q.angular_velocity[k], p.angular_velocity[slot]);
    EXPECT_EQ(q.radius[k], p.radius[slot]);
    EXPECT_EQ(q.mass[k], p.mass[slot]);
  }
}

TEST(GrainCsv, WriteRefusesToOverwrite) {
  TempCsv f("keep me\n");
  hf::Particles p;
  p.add(hf::Vec3::Zero(), 1.0);
  try {
    hf::write_grain_csv(f.path.string(), p);
    FAIL() << "overwrote";
  } catch (const hf::IoError& e) {
    EXPECT_EQ(std::string(e.what()), "grain CSV " + f.path.string() + ": already exists, not overwritten");
  }
  std::ifstream in(f.path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "keep me");
  EXPECT_NO_THROW(hf::write_grain_csv(f.path.string(), p, /*overwrite=*/true));
  EXPECT_EQ(hf::read_grain_csv(f.path.string()).size(), 1u);
}

}  // namespace
