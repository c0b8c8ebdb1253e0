// The run.h5 contract as the analysis reads it, and the analyze command's file handling.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "hdf5_util.hpp"
#include "hopper_geometry.hpp"
#include "read_text_file.hpp"
#include "run_file.hpp"
#include "synthetic_run.hpp"

using namespace hf::analysis;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("hf_runfile_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(AnalysisRunFile, ReadsFloat32FramesAndFixedLengthStrings) {
  const fs::path p = temp_dir() / "f32.h5";
  SyntheticRunWriter::Options o;
  o.single_precision = true;
  o.fixed_length_strings = true;
  auto cfg = synthetic_config({8, 50, 30}, 1, 2, 0.5);
  {
    SyntheticRunWriter w(p.string(), cfg, {1.0, 1.2, 0.8}, o);
    // Written out of time order: the reader sorts frames by time... here by name, which is time order.
    w.write_frame(1.0, {0, 2}, {0.1, 0.2, 0.3, 1.5, 2.5, 3.25}, {1, 2, 3, 4, 5, 6}, {3, 7});
    w.write_frame(1.5, {1}, {9, 8, 7}, {0, 0, -1}, {2});
  }
  const RunFile run(p.string());
  EXPECT_EQ(run.config_text("hopper.angle"), "50");
  EXPECT_DOUBLE_EQ(run.config_real("hopper.outlet_diameter"), 8);
  ASSERT_EQ(run.frames().size(), 2u);
  EXPECT_DOUBLE_EQ(run.frames()[1].time, 1.5);
  const Frame f = run.read_frame(0);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f.x[0], 0.1, 1e-7);  // float32 storage
  EXPECT_DOUBLE_EQ(f.z[1], 3.25);
  EXPECT_DOUBLE_EQ(f.vz[1], 6);
  EXPECT_DOUBLE_EQ(f.coordination[1], 7);
  EXPECT_NEAR(f.volume[1], std::numbers::pi / 6 * 0.8 * 0.8 * 0.8, 1e-15);  // diameter of grain id 2
  const HopperGeometry g = HopperGeometry::from_config(run.config());
  EXPECT_NEAR(g.wall_radius(10), 4 + 10 / std::tan(50 * std::numbers::pi / 180), 1e-12);
  fs::remove_all(temp_dir());
}

TEST(AnalysisRunFile, BadHopperKeyIsNamedWithValueAndRange) {
  auto cfg = synthetic_config({8, 50, 30}, 1, 2, 0.5);
  cfg["hopper.angle"] = "95";
  try {
    HopperGeometry::from_config(cfg);
    FAIL() << "angle 95 accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("hopper.angle"), std::string::npos) << m;
    EXPECT_NE(m.find("95"), std::string::npos) << m;
    EXPECT_NE(m.find("90"), std::string::npos) << m;
  }
  cfg.erase("hopper.angle");
  EXPECT_THROW(HopperGeometry::from_config(cfg), std::invalid_argument);
  // A number followed by bytes is not a number; the bytes of a damaged or foreign file are quoted
  // as a terminal can show them (fuzz/run_contents_fuzz.cpp's refusals printed them raw).
  cfg["hopper.angle"] = std::string("9\x01\xff", 3);
  try {
    HopperGeometry::from_config(cfg);
    FAIL() << "binary angle accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/config hopper.angle = '9\\x01\\xff': accepted range"), std::string::npos)
        << e.what();
  }
}

TEST(AnalysisRunFile, DischargeDatasetsOfDifferentLengthsAreCutToTheCommonPrefix) {
  // What a kill -9 during a flush leaves: one dataset extended further than the others.
  const fs::path p = temp_dir() / "torn.h5";
  {
    SyntheticRunWriter w(p.string(), synthetic_config({8, 50, 30}, 1, 2, 0.5), {1.0, 1.0});
    DischargeRecord d;
    d.time = {0.01, 0.02, 0.03, 0.04, 0.05};
    d.grains_passed = {0, 1, 2};
    d.mass_passed = {0, 0.5, 1.0, 1.5};
    w.write_discharge(d);
  }
  const DischargeRecord r = RunFile(p.string()).discharge();
  EXPECT_EQ(r.time, (std::vector<double>{0.01, 0.02, 0.03}));
  EXPECT_EQ(r.grains_passed, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(r.mass_passed, (std::vector<double>{0, 0.5, 1.0}));
  fs::remove_all(temp_dir());
}

TEST(AnalysisRunFile, MissingFileOrGroupIsAnError) {
  EXPECT_THROW(RunFile("/nonexistent/run.h5"), FileError);
  const fs::path p = temp_dir() / "empty.h5";
  { H5Id f = create_file(p.string()); }
  EXPECT_THROW(RunFile r(p.string()), FileError);
  fs::remove_all(temp_dir());
}

TEST(AnalysisCommand, WritesOutputsRefusesToOverwriteAndCopiesProvenance) {
  const fs::path d = temp_dir();
  SyntheticRunSpec spec;
  spec.frames = 60;
  write_periodic_run((d / "run.h5").string(), spec);
  const std::string base = std::string(HOPPERFLOW_BINARY) + " analyze " + (d / "run.h5").string() + " --quiet --probe-z 8 --axis-spacing 0.1 --grid-points 60 --sf-cutoff 3 --sf-sigma 1 --threads 1";
  // --quiet silences the progress only: the findings table still goes to stdout.
  ASSERT_EQ(std::system((base + " > " + (d / "stdout.txt").string() + " 2>/dev/null").c_str()), 0);
  EXPECT_NE(read_text_file(d / "stdout.txt").find("findings at the probe z = 8 D"), std::string::npos);
  ASSERT_TRUE(fs::exists(d / "analysis.h5"));
  ASSERT_TRUE(fs::exists(d / "summary.json"));
  const std::string json = read_text_file(d / "summary.json");
  for (const char* key : {"probe_z", "period_velocity", "period_coordination", "max_autocorrelation_velocity",
                          "period_velocity_status", "peak_lag_velocity", "band_velocity", "max_lag",
                          "periods_in_window", "stack_periods_requested", "stack_periods_note",
                          "lag_velocity_coordination_text",
                          "velocity_mean", "velocity_std", "velocity_cov", "coordination_mean", "coordination_std",
                          "coordination_cov", "lag_velocity_coordination", "discharge_rate", "discharge_r2",
                          "coordination_body_mean", "solid_fraction_body_mean", "onset_z_velocity",
                          "onset_z_coordination", "\"hopper.angle\": \"60\"", "\"run_version\": \"synthetic\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  {
    H5Id f = open_file_read((d / "analysis.h5").string());
    H5Id cfg = open_group(f, "/config");
    EXPECT_EQ(read_attributes_as_text(cfg).at("hopper.outlet_diameter"), "6");
    EXPECT_EQ(read_attributes_as_text(cfg).at("version"), "synthetic");
  }
  // A second run without --force fails and leaves the first outputs untouched.
  fs::resize_file(d / "summary.json", 5);
  EXPECT_NE(std::system((base + " 2>/dev/null").c_str()), 0);
  EXPECT_EQ(fs::file_size(d / "summary.json"), 5u);
  EXPECT_EQ(std::system((base + " --force 2>/dev/null").c_str()), 0);
  EXPECT_GT(fs::file_size(d / "summary.json"), 100u);
  // A longest lag beyond half the window (60 frames: 29 intervals of 0.002, 0.058) is refused, naming
  // the option, the value and the accepted range, and writes nothing.
  EXPECT_NE(std::system((base + " --max-lag 0.07 --out " + (d / "y.h5").string() + " --summary " + (d / "y.json").string() +
                         " 2> " + (d / "stderr.txt").string()).c_str()),
            0);
  const std::string refused = read_text_file(d / "stderr.txt");
  for (const char* part : {"--max-lag = 0.07", "accepted range [0.002, 0.058] time units"})
    EXPECT_NE(refused.find(part), std::string::npos) << refused;
  EXPECT_FALSE(fs::exists(d / "y.h5") || fs::exists(d / "y.json"));
  // A window with no frames is refused, naming the window, and writes nothing.
  EXPECT_NE(std::system((base + " --window-start 50 --window-end 60 --out " + (d / "x.h5").string() + " 2>/dev/null").c_str()), 0);
  EXPECT_FALSE(fs::exists(d / "x.h5"));
  fs::remove_all(d);
}

TEST(AnalysisCommand, HelpListsOptionsWithDefaults) {
  const fs::path out = temp_dir() / "help.txt";
  ASSERT_EQ(std::system((std::string(HOPPERFLOW_BINARY) + " analyze --help > " + out.string()).c_str()), 0);
  const std::string help = read_text_file(out);
  EXPECT_NE(help.find("default: half the window"), std::string::npos);
  for (const char* opt : {"--probe-z arg (=40)", "--mls-radius arg (=5)", "--sf-cutoff arg (=8)", "--force",
                          "--probe-below-surface", "--window-start", "--axis-spacing arg (=0.01)", "--half-planes arg (=8)"})
    EXPECT_NE(help.find(opt), std::string::npos) << opt;
  fs::remove_all(temp_dir());
}

// Found by the run_contents fuzzer (docs/RELIABILITY.md): a frame with a NaN or infinite
// position reached the cell lists, whose cell coordinate of NaN was undefined. The simulator's
// watchdog never writes such a state, so the reader refuses it as damage, naming the frame,
// the grain and the value.
TEST(AnalysisRunFile, FrameWithANonFinitePositionOrVelocityIsRefusedNamingFrameAndGrain) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::vector<double> position, velocity;
    std::string what;
  };
  for (const Case& c : {Case{{0, 0, 1, 0, 0, nan}, {0, 0, -1, 0, 0, -1}, "position that is not finite (0, 0, nan)"},
                        Case{{0, 0, 1, 0, 0, 2}, {0, 0, -1, inf, 0, -1}, "velocity that is not finite (inf, 0, -1)"}}) {
    const fs::path p = temp_dir() / "nonfinite.h5";
    fs::remove(p);
    {
      SyntheticRunWriter w(p.string(), synthetic_config({8, 50, 30}, 1, 2, 0.5), {1.0, 1.0, 1.0});
      w.write_frame(1.0, {0, 2}, {0, 0, 1, 0, 0, 2}, {0, 0, -1, 0, 0, -1}, {3, 3});
      w.write_frame(1.5, {0, 2}, c.position, c.velocity, {3, 3});
    }
    const RunFile run(p.string());
    EXPECT_NO_THROW(run.read_frame(0));
    try {
      run.read_frame(1);
      ADD_FAILURE() << "no exception for " << c.what;
    } catch (const FileError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(p.string()), std::string::npos) << m;
      EXPECT_NE(m.find("frame " + run.frames()[1].name), std::string::npos) << m;
      EXPECT_NE(m.find("grain id 2 with a " + c.what), std::string::npos) << m;
    }
  }
  fs::remove_all(temp_dir());
}
