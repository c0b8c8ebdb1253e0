// Contract of the sweep file (configs/sweeps/README.md): points, assignments, output folders, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config.hpp"
#include "sweep/sweep_plan.hpp"

namespace fs = std::filesystem;

namespace {
fs::path write_sweep(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("hf_sweep_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "base.ini") << "[hopper]\nangle = 70\n";
  std::ofstream(dir / name) << text;
  return dir / name;
}
}  // namespace

TEST(SweepPlan, OneRunPerValueWithCommonAndPerValueAssignments) {
  const auto path = write_sweep("angle.ini",
                                "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 40 80\n"
                                "set = sample.seed=3\nset.80 = hopper.height=97.8\nout = runs/a\n");
  const hf::SweepPlan plan = hf::read_sweep_plan(path.string());
  EXPECT_EQ(plan.key, "hopper.angle");
  EXPECT_EQ(plan.base_config, (path.parent_path() / "base.ini").string());
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_EQ(plan.points[0].sets, (std::vector<std::string>{"sample.seed=3", "hopper.angle=40"}));
  EXPECT_EQ(plan.points[1].sets, (std::vector<std::string>{"sample.seed=3", "hopper.angle=80", "hopper.height=97.8"}));
  EXPECT_EQ(plan.points[1].out_dir, "runs/a/hopper.angle=80");
}

TEST(SweepPlan, RejectsUnknownKeysAndValuesTheRunWouldRefuse) {
  EXPECT_THROW(hf::read_sweep_plan(write_sweep("k.ini", "[sweep]\nbase = base.ini\nkey = hopper.nope\nvalues = 1\n").string()),
               hf::ConfigError);
  EXPECT_THROW(hf::read_sweep_plan(write_sweep("v.ini", "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 95\n").string()),
               hf::ConfigError);
  EXPECT_THROW(hf::read_sweep_plan(write_sweep("m.ini", "[sweep]\nkey = hopper.angle\nvalues = 40\n").string()),
               hf::ConfigError);
  EXPECT_THROW(hf::read_sweep_plan(write_sweep("s.ini", "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 40\nset.50 = a=b\n").string()),
               hf::ConfigError);
}

namespace {
// The message of the ConfigError that f throws ("" when it throws none).
template <class F>
std::string config_error_of(F f) {
  try {
    f();
  } catch (const hf::ConfigError& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

// Found by fuzz/sweep_plan_fuzz.cpp: Boost's syntax error escaped read_sweep_plan uncaught.
TEST(SweepPlan, LineThatIsNoAssignmentIsAConfigErrorNamingTheFile) {
  const auto path = write_sweep("syntax.ini", "\xff");  // the fuzzer's input, one byte
  const std::string e = config_error_of([&] { hf::read_sweep_plan(path.string()); });
  EXPECT_TRUE(has(e, "sweep file '" + path.string() + "': line 1: '\\xff' is neither [section] nor key = value")) << e;
}

TEST(SweepPlan, PointConfigIsTheBaseThenThePointThenTheCommonOverridesAsTheRunResolvesIt) {
  const auto path = write_sweep("r.ini",
                                "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 40 80\n"
                                "set = time.duration=3\nset.80 = hopper.height=97.8\nout = runs/r\n");
  const hf::SweepPlan plan = hf::read_sweep_plan(path.string());
  const hf::Config c = hf::resolve_point_config(plan, plan.points[1], {"time.duration=7", "sample.seed=5"});
  EXPECT_EQ(c.str("hopper.angle"), "80");
  EXPECT_EQ(c.str("hopper.height"), "97.8");
  EXPECT_EQ(c.str("time.duration"), "7");  // the sweep's --set wins over the sweep file's `set`
  EXPECT_EQ(c.str("sample.seed"), "5");
  EXPECT_EQ(c.str("output.file"), "runs/r/hopper.angle=80/run.h5");
  EXPECT_EQ(hf::point_assignments(plan.points[1], {"sample.seed=5"}),
            (std::vector<std::string>{"time.duration=3", "hopper.angle=80", "hopper.height=97.8", "sample.seed=5"}));
}

TEST(SweepPlan, CommonOverrideIsRefusedAtThePointWhereItBreaksACrossKeyRule) {
  const auto path = write_sweep("w.ini", "[sweep]\nbase = base.ini\nkey = output.window_start\nvalues = 1 6\n");
  const hf::SweepPlan plan = hf::read_sweep_plan(path.string());
  // window_start <= window_end: fine at 1, broken at 6 (each valid on its own).
  EXPECT_EQ(hf::resolve_point_config(plan, plan.points[0], {"output.window_end=3"}).str("output.window_end"), "3");
  const std::string e = config_error_of([&] { hf::resolve_point_config(plan, plan.points[1], {"output.window_end=3"}); });
  EXPECT_TRUE(has(e, "point output.window_start = 6")) << e;
  EXPECT_TRUE(has(e, "output.window_start = '6'")) << e;
  EXPECT_TRUE(has(e, "must be <= output.window_end = '3'")) << e;
}

TEST(SweepPlan, BadCommonOverrideNamesKeyValueRangeAndPoint) {
  const auto path = write_sweep("b.ini", "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 40 80\n");
  const hf::SweepPlan plan = hf::read_sweep_plan(path.string());
  const std::string range = config_error_of([&] { hf::resolve_point_config(plan, plan.points[0], {"contact.damping_ratio=1.5"}); });
  EXPECT_TRUE(has(range, "point hopper.angle = 40")) << range;
  EXPECT_TRUE(has(range, "contact.damping_ratio = '1.5'")) << range;
  EXPECT_TRUE(has(range, "[0, 1)")) << range;
  const std::string unknown = config_error_of([&] { hf::resolve_point_config(plan, plan.points[0], {"hopper.nope=1"}); });
  EXPECT_TRUE(has(unknown, "point hopper.angle = 40")) << unknown;
  EXPECT_TRUE(has(unknown, "hopper.nope = '1': unknown key")) << unknown;
}

TEST(SweepPlan, CommonOverrideOfAKeyThePointGivesItselfIsRefused) {
  const auto path = write_sweep("o.ini",
                                "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 40 80\nset.80 = hopper.height=97.8\n");
  const hf::SweepPlan plan = hf::read_sweep_plan(path.string());
  // Each would replace the point's own value at every point (all points the same run, or one file).
  for (const std::string s : {"hopper.angle=50", "output.file=x.h5"})
    for (const auto& p : plan.points) {
      const std::string e = config_error_of([&] { hf::resolve_point_config(plan, p, {s}); });
      EXPECT_TRUE(has(e, "point hopper.angle = " + p.value) && has(e, "--set '" + s + "'")) << s << ": " << e;
    }
  const std::string e = config_error_of([&] { hf::resolve_point_config(plan, plan.points[1], {"hopper.height=50"}); });
  EXPECT_TRUE(has(e, "sweep.set.80")) << e;
  // The point 40 has no height of its own: there the common height is the point's height.
  EXPECT_EQ(hf::resolve_point_config(plan, plan.points[0], {"hopper.height=50"}).str("hopper.height"), "50");
}

TEST(SweepPlan, SweepFileAssignmentsAreCheckedAsEachPointsResolvedConfig) {
  // Each assignment valid alone; the combination breaks window_start <= window_end at the point 6.
  const std::string e = config_error_of([] {
    hf::read_sweep_plan(write_sweep("c.ini",
                                    "[sweep]\nbase = base.ini\nkey = output.window_start\nvalues = 1 6\n"
                                    "set = output.window_end=3\n").string());
  });
  EXPECT_TRUE(has(e, "point output.window_start = 6") && has(e, "must be <= output.window_end")) << e;
  // A point's own set.<value> may not relabel it, nor may the common set name the sweep key or output file.
  EXPECT_THROW(hf::read_sweep_plan(write_sweep("l.ini", "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 40\n"
                                                        "set.40 = hopper.angle=50\n").string()),
               hf::ConfigError);
  EXPECT_THROW(hf::read_sweep_plan(write_sweep("f.ini", "[sweep]\nbase = base.ini\nkey = hopper.angle\nvalues = 40\n"
                                                        "set = output.file=one.h5\n").string()),
               hf::ConfigError);
}
