// The in-situ Eulerian record (output.eulerian = on, /eulerian of run.h5): `hopperflow analyze`
// gives the same summary from it as from the run's frames, bit for bit (one sampling code, both
// in single precision); a resumed run continues it bit for bit; without window frames the run
// keeps only the coarse frames; the analysis refuses sampling options the record was not made with.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "analyzer.hpp"
#include "child_run.hpp"
#include "hdf5_util.hpp"
#include "io/run_file.hpp"
#include "sim/run_checkpoint.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;
using analysis::AnalysisResult;
using analysis::AnalysisSettings;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

AnalysisResult analyze(const std::string& run, const std::string& source) {
  AnalysisSettings s;
  s.source = source;
  s.probe_z = 3;
  s.threads = 1;
  return analysis::analyze_run(run, s);
}

// Every /eulerian dataset of two run files, row for row.
void expect_same_record(const std::string& a_path, const std::string& b_path) {
  using namespace analysis;
  const H5Id a = open_file_read(a_path), b = open_file_read(b_path);
  const std::vector<std::string> fields = {"time", "surface", "axis/speed", "axis/vertical_velocity",
                                           "axis/coordination", "axis/solid_fraction", "halfplane/vertical_velocity",
                                           "halfplane/radial_velocity", "halfplane/speed", "halfplane/coordination",
                                           "halfplane/solid_fraction", "axis_z", "grid/r", "grid/z"};
  for (const auto& f : fields) {
    const auto x = read_doubles(a, "/eulerian/" + f), y = read_doubles(b, "/eulerian/" + f);
    ASSERT_EQ(x.size(), y.size()) << f;
    for (std::size_t k = 0; k < x.size(); ++k) ASSERT_TRUE(same_bits(x[k], y[k])) << f << "[" << k << "]";
  }
}

struct InSituRun {
  TempDir dir{"insitu"};
  std::string ini;
  // Window 0.2 .. 0.4 sampled every 0.01; a checkpoint at 0.3 only (inside the window, before the end).
  explicit InSituRun(const std::string& frames) {
    write_tiny_hopper_grains(dir.path / "grains.csv");
    ini = (dir.path / "run.ini").string();
    write_config(ini, dir.path / "grains.csv", 0.45, 0.3, "eulerian = on\nwindow_frames = " + frames + "\n");
  }
  std::string run(const std::string& name) {
    EXPECT_EQ(run_binary({"run", ini, "--out", (dir.path / name).string()}), 0);
    return (dir.path / name / "run.h5").string();
  }
};

TEST(InSituRecord, AnalysesToTheSameSummaryAsTheFramesBitwise) {
  InSituRun r("on");
  const std::string run = r.run("a");
  const AnalysisResult from_frames = analyze(run, "frames"), from_record = analyze(run, "eulerian");
  EXPECT_EQ(from_frames.settings.at("source"), "frames");
  EXPECT_EQ(from_record.settings.at("source"), "eulerian");
  EXPECT_EQ(analyze(run, "auto").settings.at("source"), "eulerian");
  ASSERT_EQ(from_frames.summary.size(), from_record.summary.size());
  std::size_t finite = 0;
  for (const auto& [key, value] : from_frames.summary) {
    ASSERT_TRUE(from_record.summary.count(key)) << key;
    EXPECT_TRUE(same_bits(value, from_record.summary.at(key))) << key << ": " << value << " vs " << from_record.summary.at(key);
    finite += std::isfinite(value);
  }
  EXPECT_GT(finite, 20u) << "too few finite summary numbers for the comparison to say much";
  EXPECT_EQ(from_frames.summary_text, from_record.summary_text);
  for (const char* map : {"/axis/series/speed", "/axis/series/solid_fraction", "/halfplane/series/coordination",
                          "/halfplane/series/solid_fraction", "/surface_height"}) {
    const auto& x = from_frames.get(map);
    const auto& y = from_record.get(map);
    ASSERT_EQ(x.size(), y.size()) << map;
    std::size_t present = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      ASSERT_TRUE(same_bits(x[k], y[k]) || (std::isnan(x[k]) && std::isnan(y[k]))) << map << "[" << k << "]";
      present += std::isfinite(x[k]);
    }
    EXPECT_GT(present, 0u) << map << " is all missing";
  }
  EXPECT_EQ(from_frames.get("/time"), from_record.get("/time"));
  EXPECT_EQ(from_record.get("/time").size(), 21u);  // 0.2 .. 0.4 every 0.01
}

TEST(InSituRecord, ResumeContinuesTheRecordBitForBit) {
  InSituRun r("off");
  const std::string uninterrupted = r.run("a");
  // A finished run resumed from its last checkpoint (t = 0.3, inside the window) is what a kill
  // after that checkpoint leaves: the rows after 0.3 are cut and sampled again.
  const std::string replayed = r.run("b");
  ASSERT_EQ(run_binary({"run", r.ini, "--out", (r.dir.path / "b").string(), "--resume"}), 0);
  expect_same_record(uninterrupted, replayed);

  // SIGINT just after that checkpoint: the stop's checkpoint lands inside the window.
  const std::string c_out = (r.dir.path / "c").string();
  int status = 0;
  const pid_t pid = spawn_run_until_file({r.ini, "--out", c_out}, fs::path(c_out) / "run.checkpoint.h5", status);
  ASSERT_GT(pid, 0) << "the run did not start or ended before its checkpoint (status " << status << ")";
  ASSERT_EQ(kill(pid, SIGINT), 0);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << "status " << status;
  const RunCheckpoint at_stop = read_run_checkpoint(c_out + "/run.checkpoint.h5");
  EXPECT_GE(at_stop.step, 3000u);
  ASSERT_EQ(run_binary({"run", r.ini, "--out", c_out, "--resume"}), 0);
  expect_same_record(uninterrupted, c_out + "/run.h5");
}

TEST(InSituRecord, WithoutWindowFramesTheRunKeepsOnlyTheCoarseFrames) {
  InSituRun r("auto");
  RunFileReader run(r.run("a"));
  const auto frames = run.frames();
  ASSERT_EQ(frames.size(), 10u);  // 0, 0.05, ..., 0.45
  for (std::size_t k = 0; k < frames.size(); ++k) EXPECT_NEAR(frames[k].time, 0.05 * k, 1e-12);
}

TEST(InSituRecord, AnalysisRefusesASamplingTheRecordWasNotMadeWith) {
  InSituRun r("off");
  const std::string run = r.run("a");
  AnalysisSettings s;
  s.probe_z = 3;
  s.sampler.mls.radius = 4;
  try {
    analysis::analyze_run(run, s);
    FAIL() << "a record sampled with an MLS radius of 5 was analysed as if sampled with 4";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--mls-radius = 4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sampled with 5"), std::string::npos) << e.what();
  }
  s.source = "frames";  // the coarse frames 0.2, 0.25, .., 0.4 are sampled anew, at any radius
  EXPECT_EQ(analysis::analyze_run(run, s).get("/time").size(), 5u);
}

}  // namespace
}  // namespace hf
