// The state of a sweep point told from its files alone (sweep/sweep_status.hpp): each state from
// the files that make it, and the lock that says "running" let go of when its holder is killed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sweep/point_marker.hpp"
#include "sweep/sweep_status.hpp"
#include "temp_dir.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

struct Point {
  TempDir dir{"status"};
  SweepPoint point{"40", {}, {}, (dir.path / "hopper.angle=40").string()};
  Point() { fs::create_directories(point.out_dir); }
  void file(const std::string& name, const std::string& text = "x") const {
    std::ofstream(fs::path(point.out_dir) / name) << text;
  }
  void marker(const std::string& state, const std::string& step, int code = 0) const {
    write_point_marker(point.out_dir, PointMarker::now(state, step, code));
  }
  PointStatus status(bool skip_analysis = false) const { return point_status(point, skip_analysis); }
};

TEST(SweepStatus, NoFilesIsNotStarted) {
  TempDir dir("status_none");
  const SweepPoint p{"1", {}, {}, (dir.path / "never").string()};
  EXPECT_EQ(point_status(p).state, PointState::NotStarted);
  EXPECT_STREQ(state_name(point_status(p).state), "not started");
}

TEST(SweepStatus, HeldLockIsRunningWithTheLastProgressLineOfRunLog) {
  Point p;
  p.marker("running", "run");
  p.file("run.log", "---- hopperflow run x\nprogress: fill  t = 3 / 20\nfill: settled\nprogress: discharge  t = 0.52 / 2\n");
  {
    const auto lock = PointLock::take(p.point.out_dir);
    ASSERT_TRUE(lock);
    EXPECT_TRUE(point_lock_held(p.point.out_dir));
    const PointStatus s = p.status();
    EXPECT_EQ(s.state, PointState::Running);
    EXPECT_TRUE(has(s.detail, "progress: discharge  t = 0.52 / 2")) << s.detail;
    EXPECT_TRUE(has(s.detail, "pid " + std::to_string(getpid()))) << s.detail;
    // Another runner cannot take the point meanwhile.
    EXPECT_FALSE(PointLock::take(p.point.out_dir));
  }
  EXPECT_FALSE(point_lock_held(p.point.out_dir));
  // The lock gone and point.state still "running": the runner died; nothing to continue from
  // but a run file: failed, with what to do.
  p.file("run.h5");
  const PointStatus died = p.status();
  EXPECT_EQ(died.state, PointState::Failed);
  EXPECT_TRUE(has(died.detail, "killed during its run") && has(died.detail, "before its first checkpoint")) << died.detail;
}

TEST(SweepStatus, LockOfAKilledRunnerIsFreeAndItsCheckpointMakesThePointInterrupted) {
  Point p;
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  if (child == 0) {
    auto lock = PointLock::take(p.point.out_dir);
    write_point_marker(p.point.out_dir, PointMarker::now("running", "run"));
    const char c = lock ? 1 : 0;
    if (write(ready[1], &c, 1) != 1) _exit(1);
    pause();
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 1) << "the child did not get the lock";
  EXPECT_EQ(p.status().state, PointState::Running);
  ASSERT_EQ(kill(child, SIGKILL), 0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);
  EXPECT_FALSE(point_lock_held(p.point.out_dir));
  p.file("run.h5");
  p.file("run.checkpoint.h5");
  const PointStatus s = p.status();
  EXPECT_EQ(s.state, PointState::Interrupted);
  EXPECT_TRUE(has(s.detail, "killed during its run") && has(s.detail, "from run.checkpoint.h5")) << s.detail;
  EXPECT_TRUE(has(s.detail, "pid " + std::to_string(child))) << s.detail;
}

TEST(SweepStatus, KilledInTheFillBeforeAnyCheckpointStartsAfreshSoItIsInterrupted) {
  Point p;
  p.marker("running", "run");
  p.file("run.log", "fill: 300 grains\n");
  EXPECT_EQ(p.status().state, PointState::Interrupted);
}

TEST(SweepStatus, SummaryJsonIsFinished) {
  Point p;
  p.marker("finished", "analyze");
  p.file("summary.json", "{}");
  EXPECT_EQ(p.status().state, PointState::Finished);
  EXPECT_TRUE(point_finished(p.point, false));
}

TEST(SweepStatus, FailedStepNamesItsExitAndTheLastLineOfItsLog) {
  Point p;
  p.marker("failed", "run", 2);
  p.file("run.log", "---- hopperflow run x\nerror: config: sample.grains = '300': too many\n\n");
  PointStatus s = p.status();
  EXPECT_EQ(s.state, PointState::Failed);
  EXPECT_TRUE(has(s.detail, "run exited 2")) << s.detail;
  EXPECT_TRUE(has(s.detail, "last line of run.log: error: config: sample.grains = '300': too many")) << s.detail;
  p.marker("failed", "analyze", 1);
  p.file("analyze.log", "analyze: frame 1/2\nhopperflow analyze: probe height 40 D: accepted range [0, 9] D\n");
  s = p.status();
  EXPECT_EQ(s.state, PointState::Failed);
  EXPECT_TRUE(has(s.detail, "analyze exited 1") && has(s.detail, "analyze.log: hopperflow analyze: probe height 40"))
      << s.detail;
}

TEST(SweepStatus, RunStoppedBySignalIsInterruptedWhereItStopped) {
  Point p;
  p.marker("interrupted", "run", 130);
  p.file("run.checkpoint.h5");
  p.file("run.log", "progress: discharge  t = 0.2 / 2\nwarning: interrupted at t = 0.3: checkpoint written to c.h5\n"
                    "progress: discharge  t = 0.3 / 2\n");
  const PointStatus s = p.status();
  EXPECT_EQ(s.state, PointState::Interrupted);
  EXPECT_TRUE(has(s.detail, "exit 130") && has(s.detail, "warning: interrupted at t = 0.3")) << s.detail;
  EXPECT_FALSE(point_finished(p.point, false));
}

TEST(SweepStatus, RunWithoutAnalysisIsFinishedOnlyForASweepWithoutAnalysis) {
  Point p;
  p.marker("finished", "run");
  p.file("run.h5");
  EXPECT_EQ(p.status(true).state, PointState::Finished);
  EXPECT_TRUE(point_finished(p.point, true));
  const PointStatus with = p.status(false);
  EXPECT_EQ(with.state, PointState::Interrupted);
  EXPECT_TRUE(has(with.detail, "without its analysis")) << with.detail;
  EXPECT_FALSE(point_finished(p.point, false));
}

TEST(SweepStatus, FilesOfARunWithoutPointStateAreInterruptedWithACheckpointElseFailed) {
  Point p;
  p.file("run.log", "error: something\n");
  PointStatus s = p.status();
  EXPECT_EQ(s.state, PointState::Failed);
  EXPECT_TRUE(has(s.detail, "error: something")) << s.detail;
  p.file("run.checkpoint.h5");
  EXPECT_EQ(p.status().state, PointState::Interrupted);
}

TEST(SweepStatus, TableHasALinePerPointAndTheCountOfEachState) {
  TempDir dir("status_table");
  SweepPlan plan;
  plan.key = "hopper.angle";
  plan.points = {{"40", {}, {}, (dir.path / "a").string()}, {"100", {}, {}, (dir.path / "b").string()}};
  fs::create_directories(plan.points[0].out_dir);
  std::ofstream(fs::path(plan.points[0].out_dir) / "summary.json") << "{}";
  const std::vector<const SweepPoint*> points = {&plan.points[0], &plan.points[1]};
  const std::string t = status_table(plan, points, {point_status(plan.points[0]), point_status(plan.points[1])});
  EXPECT_EQ(t, "hopper.angle = 40   finished    summary.json\n"
               "hopper.angle = 100  not started\n"
               "2 points: 1 not started, 1 finished\n");
}

}  // namespace
}  // namespace hf
