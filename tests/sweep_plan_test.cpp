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
