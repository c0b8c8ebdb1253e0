// `hopperflow run` with a generated sample: the fill settles the grains inside the
// closed hopper below its inlet, a second run with the same fill config reuses the
// saved packing, and bad input ends with a message naming key and value, a non-zero
// exit and nothing earlier overwritten.
#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "io/run_file.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string err;
};

Result run_binary(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(HOPPERFLOW_BINARY) + " " + args + " --quiet > /dev/null 2> '" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

// 120 grains, COV 0.3, in a cone L = 3, 60 degrees, inlet at H = 5; soft contacts, strong
// fill damping so that the fill takes a few thousand steps.
void write_small_config(const fs::path& ini, const fs::path& fill_state) {
  std::ofstream out(ini);
  out << "[sample]\ngrains = 120\ndistribution = uniform\ncov_diameter = 0.3\nseed = 3\n"
      << "[hopper]\noutlet_diameter = 3\nangle = 60\nheight = 5\nremoval_depth = 2\n"
      << "[contact]\nkn = 1e4\nkt = 1e4\ndamping_ratio = 0.3\n"
      << "[time]\ndt = 1e-4\nduration = 0.05\n"
      << "[fill]\ndt = 2e-4\ndamping = 3\nke_threshold = 1e-2\nmax_time = 20\nstate = " << fill_state.string() << "\n"
      << "[output]\ninterval = 0.01\ncoarse_interval = 0.01\nwindow_start = 0\nwindow_end = 0\nprecision = float64\n"
      << "[run]\nthreads = 1\n";
}

TEST(RunFill, SettledGrainsLieInsideTheHopperBelowItsInletAndASecondRunReusesTheFill) {
  TempDir dir("fill");
  const fs::path ini = dir.path / "small.ini", state = dir.path / "shared_fill.h5";
  write_small_config(ini, state);
  const Result first = run_binary("run '" + ini.string() + "' --out '" + (dir.path / "a").string() + "'", dir.path);
  ASSERT_EQ(first.code, 0) << first.err;
  ASSERT_TRUE(fs::exists(state));
  const Result second = run_binary("run '" + ini.string() + "' --out '" + (dir.path / "b").string() + "'", dir.path);
  ASSERT_EQ(second.code, 0) << second.err;

  RunFileReader a((dir.path / "a" / "run.h5").string()), b((dir.path / "b" / "run.h5").string());
  auto ca = a.config(), cb = b.config();
  EXPECT_EQ(ca["fill.reused"], "0");
  EXPECT_EQ(cb["fill.reused"], "1");
  EXPECT_EQ(ca["fill.key"], cb["fill.key"]);
  ASSERT_FALSE(ca["sample.realised_cov"].empty());
  EXPECT_NEAR(std::stod(ca["sample.realised_cov"]), 0.3, 0.05);
  EXPECT_FALSE(ca["fill.steps"].empty());
  const auto fa = a.frame(a.frames().front().index), fb = b.frame(b.frames().front().index);
  EXPECT_EQ(fa.time, 0.0);
  ASSERT_EQ(fa.id, fb.id);
  for (std::size_t k = 0; k < fa.id.size(); ++k) EXPECT_EQ(fa.position[k], fb.position[k]);

  // Settled: inside the cone (r(z) = 1.5 + z / tan 60), above the plug, tops below H = 5.
  const double cot = 1 / std::tan(60 * std::numbers::pi / 180);
  const auto diam = a.grain_diameters();
  ASSERT_GT(fa.id.size(), 60u);
  ASSERT_LE(fa.id.size(), 120u);
  for (std::size_t k = 0; k < fa.id.size(); ++k) {
    const Vec3 x = fa.position[k];
    const double r = 0.5 * diam[fa.id[k]];
    EXPECT_LE(x.z() + r, 5.0 + 1e-12);
    EXPECT_GT(x.z(), r - 0.05 * r);  // on or above the plug (overlap below 5%)
    EXPECT_LT(std::hypot(x.x(), x.y()), 1.5 + x.z() * cot);
    EXPECT_LT(fa.velocity[k].norm(), 1.0);
  }
}

struct BadCase {
  std::string set;       // --set argument(s)
  std::string key;       // must appear in the message
  std::string value;     // must appear in the message
};

TEST(RunInputs, BadInputNamesKeyAndValueExitsNonZeroAndOverwritesNothing) {
  TempDir dir("inputs");
  const fs::path ini = dir.path / "small.ini";
  write_small_config(ini, dir.path / "fill.h5");
  {
    std::ofstream bad_mesh(dir.path / "garbage.stl");
    bad_mesh << "this is not a mesh\n";
  }
  const std::vector<BadCase> cases = {
      {"hopper.outlet_diameter=-1", "hopper.outlet_diameter", "-1"},
      {"contact.kn=abc", "contact.kn", "abc"},
      {"hopper.mesh=geometry/no_such_hopper.obj", "hopper.mesh", "no_such_hopper.obj"},
      {"hopper.mesh=" + (dir.path / "garbage.stl").string(), "hopper.mesh", "garbage.stl"},
      {"hopper.bogus=1", "hopper.bogus", "1"},
      {"sample.cov_diameter=0.7", "sample.cov_diameter", "0.7"},
      {"sample.grains=100000", "sample.grains", "100000"},
      {"time.dt=0.01", "time.dt", "0.01"},
  };
  for (const auto& c : cases) {
    const fs::path out = dir.path / "out";
    const Result r = run_binary("run '" + ini.string() + "' --out '" + out.string() + "' --set '" + c.set + "'", dir.path);
    EXPECT_NE(r.code, 0) << c.set;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.set << ": " << r.err;
    EXPECT_NE(r.err.find(c.value), std::string::npos) << c.set << ": " << r.err;
    EXPECT_FALSE(fs::exists(out / "run.h5")) << c.set;
    fs::remove_all(out);
  }
  // An existing run file is never replaced.
  fs::create_directories(dir.path / "kept");
  {
    std::ofstream old(dir.path / "kept" / "run.h5");
    old << "earlier output";
  }
  const Result r = run_binary("run '" + ini.string() + "' --out '" + (dir.path / "kept").string() + "'", dir.path);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("output.file"), std::string::npos) << r.err;
  std::ifstream in(dir.path / "kept" / "run.h5");
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "earlier output");
}

}  // namespace
}  // namespace hf
