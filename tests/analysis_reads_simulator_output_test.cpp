// Contract between the two sides of run.h5: what the simulator's RunFileWriter writes, the
// analysis reader reads back exactly (config strings, diameters, frames, discharge).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/config.hpp"
#include "io/run_file.hpp"
#include "run_file.hpp"

namespace fs = std::filesystem;

TEST(AnalysisReadsSimulatorOutput, ConfigFramesAndDischargeRoundTrip) {
  const fs::path dir = fs::temp_directory_path() / ("hf_contract_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  hf::Config config;
  config.set("hopper.outlet_diameter", "8");
  config.set("output.precision", "float64");
  hf::Particles grains;
  grains.add(hf::Vec3(0.5, -0.25, 3.0), 1.2, 1.0, hf::Vec3(0, 0, -1));
  grains.add(hf::Vec3(-1.0, 0.75, 4.5), 0.8, 1.0, hf::Vec3(0.1, 0, 0));
  {
    hf::RunFileWriter w((dir / "run.h5").string(), config, grains);
    w.append_frame(0.5, grains, {2, 1});
    w.append_discharge(0.5, 1, 0.25);
    w.close();
  }
  const hf::analysis::RunFile r((dir / "run.h5").string());
  EXPECT_EQ(r.config_text("hopper.outlet_diameter"), "8");
  EXPECT_EQ(r.config_real("hopper.angle"), 70.0);
  ASSERT_EQ(r.diameters().size(), 2u);
  EXPECT_EQ(r.diameters()[0], 1.2);
  ASSERT_EQ(r.frames().size(), 1u);
  EXPECT_EQ(r.frames()[0].time, 0.5);
  const auto d = r.discharge();
  ASSERT_EQ(d.mass_passed.size(), 1u);
  EXPECT_EQ(d.mass_passed[0], 0.25);
  fs::remove_all(dir);
}
