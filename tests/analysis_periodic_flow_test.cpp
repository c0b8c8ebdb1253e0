// The whole analysis on a synthetic run.h5 whose speed and coordination oscillate as a travelling
// wave of known period, lag and speed (analysis/src/synthetic_run.hpp), and on a linear velocity field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "analyzer.hpp"
#include "synthetic_run.hpp"

using namespace hf::analysis;
namespace fs = std::filesystem;

namespace {
// Period not a multiple of the frame interval; wavelength |c| T = 28 D, long against the 5 D MLS radius.
SyntheticRunSpec periodic_spec() {
  SyntheticRunSpec spec;
  spec.hopper = {6, 60, 16};
  spec.frames = 520;
  spec.flow.period = 0.0937;
  spec.flow.wave_speed = -300;  // downward
  spec.flow.lag = 0.2;          // velocity lags coordination by 0.2 T
  spec.flow.speed_amplitude = 0.2;
  spec.flow.coordination_amplitude = 1.0;
  return spec;
}

AnalysisSettings fast_settings() {
  AnalysisSettings s;
  s.axis_spacing = 0.05;
  s.grid_points = 120;
  s.probe_z = 8;
  // The solid fraction is not under test here (static lattice): a small kernel keeps the test fast.
  s.sampler.sf_cutoff = 3;
  s.sampler.sf_sigma = 1;
  s.threads = 1;  // the test machine's cores are shared: no threads spinning at barriers
  return s;
}

}  // namespace

// One test for the whole run (ctest starts each test case as its own process: a fixture shared by
// several cases would repeat the analysis for each).
TEST(AnalysisPeriodicFlow, TravellingWaveGivesPeriodLagWaveSpeedAndNormalisedDiagrams) {
  const std::string path = (fs::temp_directory_path() / ("hf_periodic_" + std::to_string(getpid()) + ".h5")).string();
  write_periodic_run(path, periodic_spec());
  AnalysisSettings settings = fast_settings();
  settings.max_lag = 0.3;  // narrower than half the window (0.52): --max-lag narrows the search
  const AnalysisResult result = analyze_run(path, settings);
  fs::remove(path);
  const AnalysisResult* result_ = &result;
  {
    SCOPED_TRACE("PeriodsWithinOnePercent");
    const double T = periodic_spec().flow.period;
    EXPECT_NEAR(result_->scalar("period_velocity"), T, 0.01 * T);
    EXPECT_NEAR(result_->scalar("period_coordination"), T, 0.01 * T);
    EXPECT_GT(result_->scalar("max_autocorrelation_velocity"), 0.9);
  }
  {
    SCOPED_TRACE("VelocityLagsCoordinationByTheImposedFraction");
    EXPECT_NEAR(result_->scalar("lag_velocity_coordination"), periodic_spec().flow.lag, 0.02);
  }
  {
    SCOPED_TRACE("WaveSpeedAndDirectionAlongTheAxis");
    const double c = periodic_spec().flow.wave_speed;
    EXPECT_NEAR(result_->scalar("wave_speed_axis_max"), c, 0.05 * std::abs(c));
    EXPECT_NEAR(result_->scalar("wave_speed_axis_min"), c, 0.05 * std::abs(c));
    EXPECT_EQ(result_->summary_text.at("wave_direction_axis"), "down");
  }
  {
    SCOPED_TRACE("HalfPlaneArrivalGradientPointsDown");
    // The wave depends on z only: the mean arrival-time gradient is vertical, pointing down.
    EXPECT_LT(result_->scalar("wave_max_halfplane_direction_z"), -0.99);
    EXPECT_LT(std::abs(result_->scalar("wave_max_halfplane_direction_r")), 0.1);
    const double c = std::abs(periodic_spec().flow.wave_speed);
    EXPECT_NEAR(result_->scalar("wave_max_halfplane_speed"), c, 0.05 * c);
  }
  {
    SCOPED_TRACE("NormalisedDiagramsHaveZeroMeanUnitVariancePerHeight");
    for (const char* q : {"speed", "coordination"}) {
      const Dataset& d = result_->at(std::string("/axis/normalised/") + q);
      const std::size_t n_t = d.dims[0], n_z = d.dims[1];
      int checked = 0;
      for (std::size_t k = 0; k < n_z; ++k) {
        double m = 0, v = 0;
        std::size_t n = 0;
        for (std::size_t t = 0; t < n_t; ++t) {
          const double x = d.data[t * n_z + k];
          if (std::isfinite(x)) {
            m += x;
            v += x * x;
            ++n;
          }
        }
        if (n < n_t / 2) continue;
        ++checked;
        EXPECT_NEAR(m / n, 0, 1e-9) << q << " z index " << k;
        EXPECT_NEAR(v / n, 1, 1e-9) << q << " z index " << k;
      }
      EXPECT_GT(checked, static_cast<int>(n_z / 2));
    }
  }
  {
    SCOPED_TRACE("ProbeStatisticsMatchTheImposedSinusoid");
    // Mean of v0 + v1 sin: v0; std: v1 / sqrt 2, reduced slightly by the MLS smoothing over a
    // wavelength of 28 D (a weighted mean of cos(k dz) over the 5 D support: above 0.93).
    const auto f = periodic_spec().flow;
    EXPECT_NEAR(result_->scalar("velocity_mean"), f.speed_mean, 0.01);
    EXPECT_NEAR(result_->scalar("velocity_std"), f.speed_amplitude / std::sqrt(2.0), 0.07 * f.speed_amplitude / std::sqrt(2.0));
    EXPECT_NEAR(result_->scalar("coordination_mean"), f.coordination_mean, 0.05);
    EXPECT_LE(result_->scalar("onset_z_velocity"), result_->scalar("probe_z"));
    EXPECT_NEAR(result_->scalar("discharge_rate"), periodic_spec().discharge_rate, 1e-9);
    EXPECT_NEAR(result_->scalar("discharge_r2"), 1.0, 1e-12);
  }
}

TEST(AnalysisPeriodicFlow, DefaultAnalysisFindsAPeriodLongerThanHalfATimeUnit) {
  // T = 0.7 in a window of 2 time units (1001 frames): the longest lag is half the window, 1.0, without
  // any option (the earlier default, 0.5, ruled this period out). Only the sampling is coarser.
  const std::string path = (fs::temp_directory_path() / ("hf_long_period_" + std::to_string(getpid()) + ".h5")).string();
  SyntheticRunSpec spec;
  spec.hopper = {6, 60, 12};
  spec.frames = 1001;
  spec.flow.period = 0.7;
  spec.flow.wave_speed = -300;
  spec.flow.lag = -0.2;  // velocity leads coordination by 0.2 T
  write_periodic_run(path, spec);
  const AnalysisSettings s = fast_settings();
  const AnalysisResult r = analyze_run(path, s);
  fs::remove(path);
  EXPECT_NEAR(r.scalar("max_lag"), 1.0, 1e-12);
  EXPECT_NEAR(r.scalar("autocorrelation_pairs"), 501, 0);
  for (const char* q : {"velocity", "coordination"}) {
    SCOPED_TRACE(q);
    EXPECT_EQ(r.summary_text.at(std::string("period_") + q + "_status"), "periodic");
    EXPECT_NEAR(r.scalar(std::string("period_") + q), 0.7, 0.01 * 0.7);
    EXPECT_EQ(r.scalar(std::string("peak_lag_") + q), r.scalar(std::string("period_") + q));
    EXPECT_GT(r.scalar(std::string("max_autocorrelation_") + q), r.scalar(std::string("band_") + q));
  }
  // The band beside A: at the probe's period, the profile's value at the probe is the summary's.
  const auto probe = static_cast<std::size_t>(std::lround(r.scalar("probe_z") / s.axis_spacing));
  EXPECT_NEAR(r.get("/autocorrelation/speed/at_period_band")[probe], r.scalar("band_velocity"), 1e-12);
  EXPECT_EQ(r.get("/autocorrelation/speed/band_at_probe").size(), r.get("/autocorrelation/lag").size());
  EXPECT_LE(r.scalar("onset_z_velocity"), r.scalar("probe_z"));
  // 2.0 / 0.7 = 2.86 periods in the window: 2 stacked of the 10 asked, said so.
  EXPECT_NEAR(r.scalar("periods_in_window"), 2.0 / r.scalar("period_velocity"), 1e-9);
  EXPECT_EQ(r.scalar("stack_periods"), 2);
  EXPECT_EQ(r.scalar("stack_periods_requested"), 10);
  EXPECT_NE(r.summary_text.at("stack_periods_note").find("stacked 2 of the 10 asked"), std::string::npos);
  EXPECT_NEAR(r.scalar("lag_velocity_coordination"), -0.2, 0.02);
  EXPECT_EQ(r.summary_text.at("lag_velocity_coordination_text"), "velocity leads coordination by 0.20 T");
}

TEST(AnalysisLinearField, HalfPlaneVelocityOfALinearFieldIsExact) {
  // A static lattice whose grains move with v = (0.1 x, 0.1 y, -1 - 0.05 z) written in float64: MLS
  // returns it at every half-plane point with a full support, so v_z = -1 - 0.05 z and v_r = 0.1 r.
  const std::string path = (fs::temp_directory_path() / ("hf_linear_" + std::to_string(getpid()) + ".h5")).string();
  const HopperGeometry hopper{10, 70, 20};
  const auto sites = lattice_in_cone(hopper, 1.0, 0.2, 3, hopper.height, 0.5);
  const std::size_t n = sites.size();
  SyntheticRunWriter w(path, synthetic_config(hopper, 0, 0.006, 0.002), std::vector<double>(n, 1.0));
  std::vector<std::uint32_t> id(n);
  std::vector<double> pos(3 * n), vel(3 * n);
  std::vector<std::uint16_t> coord(n, 6);
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = static_cast<std::uint32_t>(i);
    for (int c = 0; c < 3; ++c) pos[3 * i + c] = sites[i][c];
    vel[3 * i] = 0.1 * sites[i][0];
    vel[3 * i + 1] = 0.1 * sites[i][1];
    vel[3 * i + 2] = -1 - 0.05 * sites[i][2];
  }
  for (int f = 0; f < 4; ++f) w.write_frame(0.002 * f, id, pos, vel, coord);
  AnalysisSettings s;
  s.axis_spacing = 0.25;
  s.probe_z = 10;
  s.grid_points = 150;
  const AnalysisResult r = analyze_run(path, s);
  fs::remove(path);
  const auto& rr = r.get("/grid/halfplane/r");
  const auto& zz = r.get("/grid/halfplane/z");
  const auto& vz = r.get("/halfplane/mean/vertical_velocity");
  const auto& vr = r.get("/halfplane/mean/radial_velocity");
  const auto& c = r.get("/halfplane/mean/coordination");
  // The fields are recorded in single precision (docs/ANALYSIS.md): exact up to MLS round-off
  // (1e-9) plus the half ulp of float rounding.
  auto recorded = [](double exact) { return 1e-9 + std::abs(exact) * 0x1p-24; };
  int present = 0;
  for (std::size_t i = 0; i < rr.size(); ++i) {
    if (!std::isfinite(vz[i])) continue;
    ++present;
    EXPECT_NEAR(vz[i], -1 - 0.05 * zz[i], recorded(-1 - 0.05 * zz[i]));
    EXPECT_NEAR(vr[i], 0.1 * rr[i], recorded(0.1 * rr[i]));
    EXPECT_NEAR(c[i], 6, recorded(6));
  }
  EXPECT_GT(present, static_cast<int>(rr.size() / 2));
  // Points above the free surface (z = 20 - 0.5 at most) stay missing rather than extrapolated.
  const auto& az = r.get("/grid/axis/z");
  const auto& avz = r.get("/axis/mean/vertical_velocity");
  EXPECT_TRUE(std::isfinite(avz[static_cast<std::size_t>(az.size() / 2)]));
}
