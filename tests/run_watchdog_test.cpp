// The blow-up watchdog of `hopperflow run` (sim/watchdog.hpp): a contact overlapping beyond
// watchdog.max_overlap_fraction, or a NaN, stops the run at that step, in the fill or the
// discharge, with exit status 4, a message naming the grain, its position and the step, and a
// post-mortem frame beside the run file that never replaces an earlier one; a run it does not
// stop is bit for bit the run without it.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

#include "command_output.hpp"
#include "core/version.hpp"
#include "sim/simulation.hpp"
#include "io/h5.hpp"
#include "read_text_file.hpp"
#include "same_run_file.hpp"
#include "temp_dir.hpp"
#include "tiny_hopper.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

// Free grains (no walls, no gravity) from `csv_lines`; soft, undamped, frictionless contacts.
void write_free_grains_config(const fs::path& ini, const fs::path& csv, const std::string& csv_lines,
                              const std::string& extra = "") {
  std::ofstream(csv) << "x,y,z,vx,vy,vz,wx,wy,wz,diameter\n" << csv_lines;
  std::ofstream(ini) << "[sample]\nsource = " << csv.string() << "\n"
                     << "[world]\nwalls = none\ngravity = 0 0 0\n"
                     << "[contact]\nkn = 1\nkt = 1\ndamping_ratio = 0\nfriction = 0\nwall_friction = 0\n"
                     << "[time]\ndt = 1e-3\nduration = 1\n"
                     << "[output]\ninterval = 0.01\ncoarse_interval = 0.01\nwindow_start = 0\nwindow_end = 0\n"
                     << "precision = float64\n[run]\nthreads = 1\n"
                     << extra;
}

CommandOutput run(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"run"};
  all.insert(all.end(), args.begin(), args.end());
  all.push_back("--quiet");
  return command_output(hopperflow_command(all));
}

struct PostMortemFile {
  std::map<std::string, std::string> config, what;
  std::uint64_t step = 0;
  std::vector<std::uint32_t> id;
  std::vector<Vec3> position, velocity, angular_velocity;
  std::vector<double> radius;
};

PostMortemFile read_post_mortem(const fs::path& p) {
  const std::string path = p.string();
  h5::quiet();
  h5::Id file(h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "opening"), H5Fclose);
  PostMortemFile r;
  r.config = h5::read_all_string_attrs(h5::open_group(file, "config", path), path);
  h5::Id pm = h5::open_group(file, "postmortem", path);
  r.what = h5::read_all_string_attrs(pm, path);
  r.step = h5::read_u64_attr(pm, "step", path);
  h5::Id g = h5::open_group(file, "grains", path);
  r.id = h5::read_ints<std::uint32_t>(g, "id", H5T_NATIVE_UINT32, path);
  r.position = h5::read_vec3s(g, "position", path);
  r.velocity = h5::read_vec3s(g, "velocity", path);
  r.angular_velocity = h5::read_vec3s(g, "angular_velocity", path);
  r.radius = h5::read_doubles(g, "radius", path);
  return r;
}

TEST(RunWatchdog, GrainsPassingThroughEachOtherStopTheDischargeAtTheCheckWithAPostMortemFrame) {
  // Head-on at a closing speed of 6 on a spring of kn = 1 (omega = sqrt(k / m_eff) = 1.95): the
  // overlap is 6 / omega sin(omega t), 0.30 (0.60 of a radius) at the check of step 50 and 0.60
  // (1.19) at the check of step 100, beyond the default bound of a radius.
  TempDir dir("watchdog_overlap");
  const fs::path ini = dir.path / "pair.ini", out = dir.path / "out";
  write_free_grains_config(ini, dir.path / "pair.csv", "-0.5,0,0,3,0,0,0,0,0,1\n0.5,0,0,-3,0,0,0,0,0,1\n");
  const CommandOutput r = run({ini.string(), "--out", out.string()});
  EXPECT_EQ(r.code, 4) << r.out;
  for (const std::string& part :
       std::vector<std::string>{"watchdog: grains 0 and 1 overlap by 1.19", "beyond watchdog.max_overlap_fraction = 1",
                                "grain 0 at (-0.20", "grain 1 at (0.20", "at step 100 (time 0.1) of the discharge",
                                "post-mortem frame written to " + (out / "run.postmortem.h5").string()})
    EXPECT_NE(r.out.find(part), std::string::npos) << "'" << part << "' in: " << r.out;

  PostMortemFile pm = read_post_mortem(out / "run.postmortem.h5");
  EXPECT_EQ(pm.step, 100u);
  EXPECT_EQ(pm.what["stage"], "discharge");
  EXPECT_EQ(pm.what["reason"].rfind("grains 0 and 1 overlap by ", 0), 0u) << pm.what["reason"];
  EXPECT_NE(pm.what["message"].find("at step 100"), std::string::npos);
  ASSERT_EQ(pm.id, (std::vector<std::uint32_t>{0, 1}));
  ASSERT_EQ(pm.position.size(), 2u);
  // Each grain has moved half the overlap, 0.298, and slowed to 3 cos(omega t) = 2.94.
  EXPECT_NEAR(pm.position[0].x(), -0.202, 2e-3);
  EXPECT_NEAR(pm.position[1].x(), 0.202, 2e-3);
  EXPECT_NEAR(pm.velocity[0].x(), 2.94, 0.02);
  EXPECT_EQ(pm.velocity[0].x(), -pm.velocity[1].x());
  EXPECT_EQ(pm.angular_velocity.size(), 2u);
  EXPECT_EQ(pm.radius, (std::vector<double>{0.5, 0.5}));
  // The provenance of run.h5's /config, from the same code.
  EXPECT_EQ(pm.config["version"], version());
  EXPECT_EQ(pm.config["seed"], "1");
  EXPECT_EQ(pm.config["threads"], "1");
  EXPECT_EQ(pm.config["contact.kn"], "1");
  EXPECT_EQ(pm.config["sample.origin"], (dir.path / "pair.csv").string());
  EXPECT_EQ(RunFileReader((out / "run.h5").string()).config(), pm.config);
  // The frames before the blow-up stay readable: t = 0 .. 0.09.
  EXPECT_EQ(RunFileReader((out / "run.h5").string()).frames().size(), 10u);
}

TEST(RunWatchdog, AStepBelowThePairsStabilityLimitButBeyondAChainsBlowsUpOnSpeed) {
  // Six grains in a row, squeezed 0.01 each between the walls of a box. hopperflow run accepts
  // dt = 0.0095, 93 % of the limit it checks (a pair's, 2 / sqrt(k_n / m_eff) = 0.0102), but the
  // chain's fastest mode, 2 sqrt(k_n / m), has omega dt = 2.6 > 2: it grows every step.
  TempDir dir("watchdog_speed");
  const fs::path ini = dir.path / "chain.ini", csv = dir.path / "chain.csv";
  {
    std::ofstream grains(csv);
    grains << "x,y,z,vx,vy,vz,wx,wy,wz,diameter\n" << std::setprecision(17);
    for (int k = 0; k < 6; ++k) grains << 0.495 + 0.99 * k << ",0,0,0,0,0,0,0,0,1\n";
  }
  std::ofstream(ini) << "[sample]\nsource = " << csv.string() << "\n"
                     << "[world]\nwalls = box\nbox = 0 -1 -1 5.94 1 1\ngravity = 0 0 0\n"
                     << "[contact]\nkn = 1e4\nkt = 1\ndamping_ratio = 0\nfriction = 0\nwall_friction = 0\n"
                     << "[time]\ndt = 0.0095\nduration = 1\n"
                     << "[output]\ninterval = 0.1\ncoarse_interval = 0.1\nwindow_start = 0\nwindow_end = 0\n"
                     << "[run]\nthreads = 1\n";
  const CommandOutput r = run({ini.string(), "--out", (dir.path / "out").string()});
  EXPECT_EQ(r.code, 4) << r.out;
  // g = 0 and the grains at rest: the scale is its floor, sqrt(2 * 10 * 1), the limit ten times it.
  for (const std::string& part :
       std::vector<std::string>{"watchdog: grain 0 moves at speed 50.1", "beyond the limit 44.7214",
                                "watchdog.max_speed_factor = 10 times the free-fall scale 4.47214",
                                "grain 0 at (-0.00", "at step 17 (time 0.1615) of the discharge"})
    EXPECT_NE(r.out.find(part), std::string::npos) << "'" << part << "' in: " << r.out;
  EXPECT_TRUE(fs::exists(dir.path / "out" / "run.postmortem.h5"));
  // The same chain at dt = 0.004 (omega dt = 1.1) is a sound run.
  const CommandOutput slower = run({ini.string(), "--out", (dir.path / "slower").string(), "--set", "time.dt=0.004"});
  EXPECT_EQ(slower.code, 0) << slower.out;
}

TEST(Watchdog, ANaNVelocityStopsTheNextStepNamingTheGrainByIdWhateverItsSlot) {
  // The engine guards its own 0/0s (coincident centres, a grain on the cone's axis) and every
  // input refuses NaN, so no config provokes one: it is put in by hand.
  Particles p;
  for (int k = 0; k < 3; ++k) p.add(Vec3(3.0 * k, 0, 0), 1.0);
  p.permute({2, 0, 1});  // slots no longer ids
  SimulationSettings s;
  s.gravity = Vec3::Zero();
  s.dt = 1e-4;
  s.watchdog.stage = "discharge";
  Simulation sim(p, s);
  sim.advance(3);
  std::size_t slot = 0;
  while (sim.grains().id[slot] != 1) ++slot;
  sim.mutable_grains().velocity[slot].y() = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.step();
    ADD_FAILURE() << "a NaN velocity went through a step";
  } catch (const BlowUp& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("watchdog: grain 1 has a non-finite position or velocity (0, nan, 0); grain 1 at (3, nan, 0)",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("at step 4 (time 0.0004) of the discharge"), std::string::npos) << m;
    EXPECT_EQ(e.step, 4u);
    EXPECT_EQ(e.grains.size(), 3u);
  }
}

TEST(RunWatchdog, AFillThatSinksThroughItsPlugStopsInTheFillAndASecondRunNumbersItsPostMortem) {
  // kn = 1: the grains' weight (about 5) sinks them through the plug and each other.
  TempDir dir("watchdog_fill");
  const fs::path ini = dir.path / "soft.ini", out = dir.path / "out";
  std::ofstream(ini) << "[sample]\ngrains = 120\ncov_diameter = 0.3\nseed = 3\n"
                     << "[hopper]\noutlet_diameter = 3\nangle = 60\nheight = 5\nremoval_depth = 2\n"
                     << "[contact]\nkn = 1\nkt = 1\ndamping_ratio = 0.3\n"
                     << "[time]\ndt = 1e-4\nduration = 0.05\n"
                     << "[fill]\ndt = 2e-4\ndamping = 3\nke_threshold = 1e-2\nmax_time = 20\n"
                     << "[output]\ninterval = 0.01\ncoarse_interval = 0.01\nwindow_start = 0\nwindow_end = 0\n"
                     << "[run]\nthreads = 1\n";
  const CommandOutput first = run({ini.string(), "--out", out.string()});
  EXPECT_EQ(first.code, 4) << first.out;
  // The lowest grain on the axis, through the plug first (a wall's law: m_eff = m).
  for (const std::string& part :
       std::vector<std::string>{"watchdog: grain 0 overlaps the wall 'plug' by 1.0",
                                "of its radius, beyond watchdog.max_overlap_fraction = 1", "grain 0 at (0, 0, -0.01",
                                "at step 2550 (time 0.51) of the fill",
                                "post-mortem frame written to " + (out / "run.postmortem.h5").string()})
    EXPECT_NE(first.out.find(part), std::string::npos) << "'" << part << "' in: " << first.out;
  EXPECT_FALSE(fs::exists(out / "run.h5"));
  PostMortemFile pm = read_post_mortem(out / "run.postmortem.h5");
  EXPECT_EQ(pm.what["stage"], "fill");
  EXPECT_EQ(pm.step % 50, 0u);
  EXPECT_EQ(pm.id.size(), 120u);
  EXPECT_EQ(pm.config["sample.grains"], "120");

  const std::string kept = read_text_file(out / "run.postmortem.h5");
  const CommandOutput second = run({ini.string(), "--out", out.string()});
  EXPECT_EQ(second.code, 4) << second.out;
  EXPECT_NE(second.out.find("post-mortem frame written to " + (out / "run.postmortem.2.h5").string()),
            std::string::npos)
      << second.out;
  EXPECT_EQ(read_text_file(out / "run.postmortem.h5"), kept);
  EXPECT_EQ(read_post_mortem(out / "run.postmortem.2.h5").step, pm.step);
}

TEST(RunWatchdog, ARunItDoesNotStopIsBitwiseTheRunWithItsChecksAtTheirLoosest) {
  TempDir dir("watchdog_quiet");
  const fs::path csv = dir.path / "grains.csv", ini = dir.path / "tiny.ini";
  write_tiny_hopper_grains(csv);
  write_config(ini, csv, 0.3);
  const CommandOutput watched = run({ini.string(), "--out", (dir.path / "watched").string()});
  ASSERT_EQ(watched.code, 0) << watched.out;
  const CommandOutput loose =
      run({ini.string(), "--out", (dir.path / "loose").string(), "--set", "watchdog.max_overlap_fraction=2", "--set",
           "watchdog.max_speed_factor=1e9", "--set", "watchdog.overlap_check_interval=1000000000"});
  ASSERT_EQ(loose.code, 0) << loose.out;
  expect_same_run_file((dir.path / "watched" / "run.h5").string(), (dir.path / "loose" / "run.h5").string());
  // It did look: the largest overlap it saw is in the log.
  EXPECT_NE(read_text_file(dir.path / "watched" / "run.log").find("largest overlap 0."), std::string::npos);
}

}  // namespace
}  // namespace hf
