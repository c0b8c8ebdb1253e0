// The fill's time step (issue 13): the default fill.dt sits below half the stability limit of
// the reference sample's lightest grain, so the reference fills at the dt it asks for (a larger
// one is lowered to half the limit with a warning); and a small hopper filled at that dt
// settles into the packing the old default (1e-4) made, within the small sample's noise.
// The 1 % / 0.5 D tolerance itself was measured on the 16,330- and 50,000-grain fills
// (docs/BENCHMARKS.md "The fill's cost"); a fill of 300 grains differs by up to about 0.015
// in solid fraction between two realisations, so this test catches an unstable or grossly
// different fill, not a 1 % shift.
#include <gtest/gtest.h>

#include "temp_dir.hpp"

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/config.hpp"
#include "sim/fill.hpp"
#include "sim/run_settings.hpp"
#include "sim/sample.hpp"
#include "sim/simulation.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

const fs::path kReference = fs::path(HOPPERFLOW_SOURCE_DIR) / "configs" / "reference.ini";

double half_limit_for(double d_min, const SimulationSettings& s, double density) {
  Particles lightest;
  lightest.add(Vec3::Zero(), d_min, density);
  return 0.5 * Simulation::stable_time_step(lightest, s.grain_law, s.wall_law);
}

TEST(FillTimeStep, TheDefaultIsBelowHalfTheStabilityLimitOfTheReferenceSamplesLightestGrain) {
  TempDir dir("fill_dt");
  std::ofstream(dir.path / "empty.ini") << "";
  const Config defaults = Config::load((dir.path / "empty.ini").string());
  const Config reference = Config::load(kReference.string());
  EXPECT_EQ(reference.real("fill.dt"), defaults.real("fill.dt"));
  const double dt = defaults.real("fill.dt");
  const SimulationSettings s = settings_from_config(reference);
  const double density = reference.real("sample.density");
  // The drawn sample's lightest grain, and the lightest a uniform COV 0.4 sample can draw.
  const Sample sample = draw_sample(sample_spec_from_config(reference));
  EXPECT_LE(dt, half_limit_for(sample.min, s, density));
  EXPECT_LE(dt, half_limit_for(1 - 0.4 * std::sqrt(3.0), s, density));
}

// 300 grains of the reference's law and distribution in a cone L = 6, 70 degrees, H = 8.
struct SmallFill {
  Config config;
  explicit SmallFill(const fs::path& dir) {
    std::ofstream(dir / "small.ini") << "[sample]\ngrains = 300\ndistribution = uniform\ncov_diameter = 0.4\nseed = 5\n"
                                     << "[hopper]\noutlet_diameter = 6\nangle = 70\nheight = 8\n";
    config = Config::load((dir / "small.ini").string());
  }
  FillResult run(double dt) const {
    FillSettings fill = fill_settings_from_config(config);
    fill.dt = dt;
    const Sample sample = draw_sample(sample_spec_from_config(config));
    return run_fill(sample.diameter, Hopper::from_config(config), config.real("sample.density"),
                    settings_from_config(config), fill);
  }
};

TEST(FillTimeStep, ASmallHopperFilledAtTheDefaultStepSettlesLikeAtTheOldOne) {
  TempDir dir("fill_dt_small");
  const SmallFill small(dir.path);
  omp_set_num_threads(1);
  const double dt = small.config.real("fill.dt");
  ASSERT_GT(dt, 1e-4) << "the test compares the default with the old 1e-4";
  const FillResult now = small.run(dt), before = small.run(1e-4);
  EXPECT_EQ(now.dt, dt) << "filled at the configured step, not lowered to half the limit";
  EXPECT_LT(now.steps, before.steps);
  EXPECT_NEAR(now.solid_fraction, before.solid_fraction, 0.02);
  EXPECT_NEAR(now.surface, before.surface, 0.5);
  EXPECT_LT(now.ke_per_grain, small.config.real("fill.ke_threshold"));
  for (std::size_t k = 0; k < now.grains.size(); ++k)
    EXPECT_LE(now.grains.position[k].z() + now.grains.radius[k], 8.0) << "grain " << k;
}

}  // namespace
}  // namespace hf
