// `hopperflow sweep` with common --set overrides: each point's resolved config (base file, the
// point's values, the overrides) is checked as its run would check it before any point starts;
// a refusal names the key, the value, what is accepted and the point, exits 2, runs nothing and
// leaves earlier results as they were.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "read_text_file.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out, err;
};

Result sweep(const TempDir& dir, const std::string& args) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string cmd = std::string(HOPPERFLOW_BINARY) + " sweep " + args + " > '" + out + "' 2> '" + err + "'";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, read_text_file(out), read_text_file(err)};
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A small hopper the run's input checks accept (120 grains in a cone L = 3, 60 degrees, H = 5),
// swept over output.window_start = 1 and 6 (each valid with the base's window_end = 10).
fs::path write_window_sweep(const TempDir& dir) {
  std::ofstream(dir.path / "base.ini")
      << "[sample]\ngrains = 120\ncov_diameter = 0.3\n[hopper]\noutlet_diameter = 3\nangle = 60\nheight = 5\n"
      << "[contact]\nkn = 1e4\nkt = 1e4\n[time]\ndt = 1e-4\nduration = 0.05\n"
      << "[output]\nwindow_start = 0\nwindow_end = 10\n";
  std::ofstream(dir.path / "win.ini") << "[sweep]\nbase = base.ini\nkey = output.window_start\nvalues = 1 6\nout = "
                                      << (dir.path / "out").string() << "\n";
  return dir.path / "win.ini";
}

TEST(SweepCommand, ValidCommonOverrideReachesEveryPointsRunAfterThePointsOwnValues) {
  TempDir dir("sweep_ok");
  const Result r = sweep(dir, "'" + write_window_sweep(dir).string() + "' --dry-run --no-analysis --set time.duration=0.02");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "--set output.window_start=1 --set time.duration=0.02")) << r.out;
  EXPECT_TRUE(has(r.out, "--set output.window_start=6 --set time.duration=0.02")) << r.out;
}

TEST(SweepCommand, OverrideValidAloneButBrokenWithOnePointsValueIsRefusedBeforeAnyRun) {
  TempDir dir("sweep_cross");
  // window_end = 3 is fine for the point 1 and breaks window_start <= window_end at the point 6.
  const Result r = sweep(dir, "'" + write_window_sweep(dir).string() + "' --dry-run --no-analysis --set output.window_end=3");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, "point output.window_start = 6")) << r.err;
  EXPECT_TRUE(has(r.err, "output.window_start = '6': must be <= output.window_end = '3'")) << r.err;
  EXPECT_FALSE(has(r.out, " run ")) << r.out;  // not even the dry run's commands
}

TEST(SweepCommand, BadValueAndUnknownKeyAreRefusedNamingThePoint) {
  TempDir dir("sweep_bad");
  const std::string file = "'" + write_window_sweep(dir).string() + "' --dry-run --no-analysis";
  const Result range = sweep(dir, file + " --set hopper.angle=95");
  EXPECT_EQ(range.code, 2);
  EXPECT_TRUE(has(range.err, "point output.window_start = 1") && has(range.err, "hopper.angle = '95'") &&
              has(range.err, "(0, 90)"))
      << range.err;
  const Result unknown = sweep(dir, file + " --set hopper.nope=1");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_TRUE(has(unknown.err, "point output.window_start = 1") && has(unknown.err, "hopper.nope = '1': unknown key"))
      << unknown.err;
  // Valid as a config value but beyond what the run accepts (stability limit of the lightest grain).
  const Result dt = sweep(dir, file + " --set time.dt=0.1");
  EXPECT_EQ(dt.code, 2);
  EXPECT_TRUE(has(dt.err, "point output.window_start = 1") && has(dt.err, "time.dt = '0.1': beyond the stability limit"))
      << dt.err;
  EXPECT_FALSE(has(range.out + unknown.out + dt.out, " run ")) << range.out << unknown.out << dt.out;
}

TEST(SweepCommand, RefusedResumeRunsNothingAndLeavesTheEarlierResultsAsTheyWere) {
  TempDir dir("sweep_keep");
  const fs::path sweep_file = write_window_sweep(dir);
  const fs::path done = dir.path / "out" / "output.window_start=1";
  fs::create_directories(done);
  std::ofstream(done / "summary.json") << "earlier summary";
  std::ofstream(done / "run.h5") << "earlier run";
  const Result r = sweep(dir, "'" + sweep_file.string() + "' --resume --no-analysis --set output.window_end=3");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, "point output.window_start = 6")) << r.err;
  EXPECT_FALSE(has(r.out, " run ")) << r.out;
  EXPECT_EQ(read_text_file(done / "summary.json"), "earlier summary");
  EXPECT_EQ(read_text_file(done / "run.h5"), "earlier run");
  EXPECT_FALSE(fs::exists(dir.path / "out" / "output.window_start=6"));
}

}  // namespace
