// `hopperflow analyze` on the run.h5 of a run killed with SIGKILL (and left with an incomplete
// last frame, as a kill inside a frame write leaves it): it analyses the complete frames, says
// where the run stopped (summary run_stopped_at, the window cut there), and gives every summary
// number of the uninterrupted run analysed over the same window, bit for bit.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>

#include "child_run.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <thread>

#include "analyzer.hpp"
#include "analysis_settings.hpp"
#include "run_file.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

// What a kill between a frame's link and its datasets leaves: a frame group with its time only.
void add_incomplete_frame(const std::string& run_h5, double time) {
  const hid_t f = H5Fopen(run_h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gcreate2(f, "/frames/999999", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(g, 0);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, "time", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &time);
  H5Aclose(a);
  H5Sclose(space);
  H5Gclose(g);
  H5Fclose(f);
}

analysis::AnalysisSettings settings_for_the_tiny_hopper(double window_end, double fit_end) {
  analysis::AnalysisSettings s;
  s.probe_z = 4;
  s.body_margin = 1;
  s.discharge_fit_start = 0.1;
  s.window_end = window_end;
  s.discharge_fit_end = fit_end;
  s.threads = 1;
  return s;
}

bool same_number(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

TEST(AnalysisOfAKilledRun, AnalysesTheCompleteFramesSaysWhereItStoppedAndMatchesTheWholeRunCutThere) {
  TempDir dir("killed_analysis");
  write_tiny_hopper_grains(dir.path / "grains.csv");
  const double duration = 1.2;
  write_config(dir.path / "run.ini", dir.path / "grains.csv", duration, 0.6);
  const std::string ini = (dir.path / "run.ini").string();
  const std::vector<std::string> window = {"--set", "output.window_end=1.1"};
  auto args = [&](const std::string& out) {
    std::vector<std::string> a = {ini, "--out", (dir.path / out).string()};
    a.insert(a.end(), window.begin(), window.end());
    return a;
  };
  std::vector<std::string> whole = {"run"};
  for (const auto& a : args("whole")) whole.push_back(a);
  ASSERT_EQ(run_binary(whole), 0);

  // Killed a little after its checkpoint at t = 0.6, well inside the window [0.2, 1.1].
  int status = 0;
  const pid_t pid = spawn_run_until_file(args("killed"), dir.path / "killed" / "run.checkpoint.h5", status);
  ASSERT_GT(pid, 0) << "the run ended before its checkpoint (status " << status << ")";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run had ended by itself";
  const std::string killed = (dir.path / "killed" / "run.h5").string();
  // The kill can fall between the discharge record of a time and its frame; made certain here by
  // unlinking the newest frame, so that the discharge record is ahead of the frames.
  double last_frame = 0;
  {
    std::string newest;
    {
      analysis::RunFile run(killed);
      ASSERT_GE(run.frames().size(), 2u);
      newest = run.frames().back().name;
      last_frame = run.frames()[run.frames().size() - 2].time;
    }
    const hid_t f = H5Fopen(killed.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, ("/frames/" + newest).c_str(), H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  ASSERT_LT(last_frame, 1.1);
  add_incomplete_frame(killed, last_frame + 0.01);

  const auto cut = analysis::analyze_run(killed, settings_for_the_tiny_hopper(NAN, NAN));
  const double stopped = cut.scalar("run_stopped_at");
  ASSERT_TRUE(std::isfinite(stopped));
  EXPECT_LT(stopped, duration);
  // The window ends at the last complete frame, the discharge fit at the last discharge record.
  EXPECT_GT(stopped, last_frame);
  EXPECT_EQ(cut.scalar("window_end"), last_frame);

  // The same analysis of the whole run over the same window and discharge fit.
  const auto ref = analysis::analyze_run((dir.path / "whole" / "run.h5").string(),
                                         settings_for_the_tiny_hopper(last_frame, stopped));
  EXPECT_TRUE(std::isnan(ref.scalar("run_stopped_at")));
  std::size_t compared = 0;
  for (const auto& [key, value] : ref.summary) {
    if (key == "run_stopped_at") continue;
    ASSERT_TRUE(cut.summary.count(key)) << key;
    EXPECT_TRUE(same_number(cut.summary.at(key), value)) << key << ": " << cut.summary.at(key) << " and " << value;
    ++compared;
  }
  EXPECT_GT(compared, 20u);
  EXPECT_EQ(cut.summary.size(), ref.summary.size());
}

}  // namespace
}  // namespace hf
