// The fill writes checkpoints every output.checkpoint_interval of fill time, and at the current
// step on SIGINT; a fill resumed from one settles into the same packing, bit for bit, as the
// uninterrupted fill. Library level (run_fill, stopped or crashed at known steps) and end to end
// (`hopperflow run` stopped by SIGINT and killed -9 during its fill, then --resume).
#include <gtest/gtest.h>

#include "child_run.hpp"
#include "same_run_file.hpp"
#include "temp_dir.hpp"
#include <omp.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "core/config.hpp"
#include "io/run_file.hpp"
#include "sim/fill.hpp"
#include "sim/fill_state.hpp"
#include "sim/run_checkpoint.hpp"
#include "sim/sample.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

// 120 grains in a cone L = 3, 60 degrees, H = 5, dropped from a lattice up to z = 9.5: the fill
// settles after 15,800 steps of 2e-4 (a fraction of a second); checkpoints every 500 steps.
void write_config(const fs::path& ini) {
  std::ofstream out(ini);
  out << "[sample]\ngrains = 120\ndistribution = uniform\ncov_diameter = 0.3\nseed = 3\n"
      << "[hopper]\noutlet_diameter = 3\nangle = 60\nheight = 5\nremoval_depth = 2\n"
      << "[contact]\nkn = 1e4\nkt = 1e4\ndamping_ratio = 0.3\n"
      << "[time]\ndt = 1e-4\nduration = 0.05\n"
      << "[fill]\ndt = 2e-4\ndamping = 3\nke_threshold = 1e-2\nmax_time = 20\n"
      << "[output]\ninterval = 0.01\ncoarse_interval = 0.01\nwindow_start = 0\nwindow_end = 0\n"
      << "checkpoint_interval = 0.1\nprecision = float64\n"
      << "[run]\nthreads = 1\n";
}

constexpr std::uint64_t kCheckpointSteps = 500;  // 0.1 / 2e-4

void expect_same_fill(const FillResult& a, const FillResult& b) {
  EXPECT_FALSE(a.interrupted);
  EXPECT_FALSE(b.interrupted);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.ke_per_grain, b.ke_per_grain);
  EXPECT_EQ(a.pile_top, b.pile_top);
  EXPECT_EQ(a.trimmed, b.trimmed);
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (std::size_t k = 0; k < a.grains.size(); ++k) {
    ASSERT_EQ(a.grains.position[k], b.grains.position[k]) << "grain " << k;
    ASSERT_EQ(a.grains.velocity[k], b.grains.velocity[k]) << "grain " << k;
    ASSERT_EQ(a.grains.angular_velocity[k], b.grains.angular_velocity[k]) << "grain " << k;
    ASSERT_EQ(a.grains.radius[k], b.grains.radius[k]) << "grain " << k;
  }
}

struct FillCase {
  Config config;
  Sample sample;
  Hopper hopper;
  SimulationSettings settings;
  FillSettings fill;
  double density;
  explicit FillCase(const fs::path& ini)
      : config(Config::load(ini.string(), {})),
        sample(draw_sample(sample_spec_from_config(config))),
        hopper(Hopper::from_config(config)),
        fill(fill_settings_from_config(config)),
        density(config.real("sample.density")) {
    settings.grain_law = {config.real("contact.kn"), config.real("contact.kt"), config.real("contact.damping_ratio"),
                          config.real("contact.friction")};
    settings.wall_law = settings.grain_law;
    settings.wall_law.friction = config.real("contact.wall_friction");
    settings.skin = config.real("broadphase.skin");
  }
  FillResult run(const FillCheckpoints& ck = {}, const FillProgress& progress = {}) const {
    return run_fill(sample.diameter, hopper, density, settings, fill, progress, ck);
  }
};

TEST(FillCheckpoint, StoppedOrCrashedFillResumedFromItsCheckpointSettlesBitwiseAsTheUninterruptedOne) {
  TempDir dir("fill_ckpt");
  write_config(dir.path / "fill.ini");
  const FillCase fc(dir.path / "fill.ini");
  omp_set_num_threads(1);  // as run.threads = 1 (the result does not depend on it)

  const FillResult plain = fc.run();
  ASSERT_GT(plain.steps, 8 * kCheckpointSteps) << "the fill is too short to be stopped in the middle";
  FillCheckpoints ck;
  ck.interval = 0.1;
  ck.config_key = "test";
  ck.path = dir.file("scheduled.h5");
  // Taking checkpoints changes nothing in the fill.
  expect_same_fill(plain, fc.run(ck));

  // (1) Stopped (SIGINT's flag) at step 2600, which no checkpoint is scheduled at.
  const std::uint64_t stop_step = 2600;
  ASSERT_NE(stop_step % kCheckpointSteps, 0u);
  std::atomic<bool> stop{false};
  ck.path = dir.file("stopped.h5");
  ck.stop = &stop;
  const FillResult stopped =
      fc.run(ck, [&](double, double, std::size_t, std::uint64_t steps) { stop = steps >= stop_step; });
  EXPECT_TRUE(stopped.interrupted);
  const RunCheckpoint at_stop = read_run_checkpoint(ck.path);
  EXPECT_EQ(at_stop.stage, "fill");
  EXPECT_EQ(at_stop.config_key, "test");
  ASSERT_EQ(at_stop.step, stop_step);
  stop = false;
  ck.resume_from = &at_stop;
  expect_same_fill(plain, fc.run(ck));

  // (2) Crashed at step 3200: the last checkpoint is the scheduled one of step 3000.
  ck.path = dir.file("crashed.h5");
  ck.stop = nullptr;
  ck.resume_from = nullptr;
  EXPECT_THROW(fc.run(ck,
                      [&](double, double, std::size_t, std::uint64_t steps) {
                        if (steps == 3200) throw std::runtime_error("crash");
                      }),
               std::runtime_error);
  const RunCheckpoint scheduled = read_run_checkpoint(ck.path);
  ASSERT_EQ(scheduled.step, 3000u);
  ck.resume_from = &scheduled;
  expect_same_fill(plain, fc.run(ck));
}

// `hopperflow run ARGS` as a child, stopped by `sig` once its first fill checkpoint exists;
// returns the child's wait status.
int run_until_first_checkpoint_then(int sig, std::vector<std::string> args, const fs::path& checkpoint) {
  int status = 0;
  const pid_t pid = spawn_run_until_file(std::move(args), checkpoint, status);
  if (pid < 0) return status;
  kill(pid, sig);
  waitpid(pid, &status, 0);
  return status;
}

void expect_same_run(const fs::path& a, const fs::path& b, const Config& config) {
  const std::string key = fill_key(config);
  const double density = config.real("sample.density");
  const auto fa = read_fill_state((a / "fill.h5").string(), key, density);
  const auto fb = read_fill_state((b / "fill.h5").string(), key, density);
  ASSERT_TRUE(fa && fb);
  EXPECT_EQ(fa->info.at("fill.steps"), fb->info.at("fill.steps"));
  EXPECT_EQ(fa->info.at("fill.time"), fb->info.at("fill.time"));
  ASSERT_EQ(fa->grains.size(), fb->grains.size());
  for (std::size_t k = 0; k < fa->grains.size(); ++k) {
    ASSERT_EQ(fa->grains.position[k], fb->grains.position[k]) << "grain " << k;
    ASSERT_EQ(fa->grains.velocity[k], fb->grains.velocity[k]) << "grain " << k;
    ASSERT_EQ(fa->grains.angular_velocity[k], fb->grains.angular_velocity[k]) << "grain " << k;
  }
  expect_same_run_file((a / "run.h5").string(), (b / "run.h5").string());
  // The fill's checkpoint is gone once fill.h5 holds the packing (none is due in the discharge).
  EXPECT_FALSE(fs::exists(b / "run.checkpoint.h5"));
}

TEST(FillCheckpoint, RunStoppedOrKilledDuringItsFillResumesTheFillAndEndsBitwiseAsTheUninterruptedRun) {
  TempDir dir("fill_run");
  const fs::path ini = dir.path / "fill.ini";
  write_config(ini);
  const Config config = Config::load(ini.string(), {});
  ASSERT_EQ(run_binary({"run", ini.string(), "--out", (dir.path / "a").string()}), 0);

  for (const int sig : {SIGINT, SIGKILL}) {
    SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGKILL");
    const fs::path b = dir.path / (sig == SIGINT ? "int" : "kill");
    const int status = run_until_first_checkpoint_then(sig, {ini.string(), "--out", b.string()}, b / "run.checkpoint.h5");
    if (sig == SIGINT)
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << "status " << status;
    else
      ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
    // Stopped during the fill: a fill checkpoint, no packing, no run file yet.
    ASSERT_FALSE(fs::exists(b / "fill.h5")) << "the fill had ended";
    EXPECT_FALSE(fs::exists(b / "run.h5"));
    const RunCheckpoint at_stop = read_run_checkpoint((b / "run.checkpoint.h5").string());
    EXPECT_EQ(at_stop.stage, "fill");
    EXPECT_GT(at_stop.step, 0u);
    ASSERT_EQ(run_binary({"run", ini.string(), "--out", b.string(), "--resume"}), 0);
    expect_same_run(dir.path / "a", b, config);
  }
}

}  // namespace
}  // namespace hf
