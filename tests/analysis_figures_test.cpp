// The figure scripts run on a small synthetic analysis.h5 and write every figure.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "analysis_output.hpp"
#include "analyzer.hpp"
#include "read_text_file.hpp"
#include "synthetic_run.hpp"

using namespace hf::analysis;
namespace fs = std::filesystem;

namespace {
bool python_has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, h5py, numpy' >/dev/null 2>&1") == 0;
}

// What a case script of tests/ prints, run with analysis/plots on PYTHONPATH; "exit N" if it fails.
std::string output_of_plot_case(const std::string& script) {
  const fs::path out = fs::temp_directory_path() / ("hf_case_" + std::to_string(getpid()) + ".txt");
  const std::string source = HOPPERFLOW_SOURCE_DIR;
  const int rc = std::system(("PYTHONPATH=" + source + "/analysis/plots /usr/bin/python3 " + source + "/tests/" +
                              script + " > " + out.string()).c_str());
  const std::string text = rc == 0 ? read_text_file(out) : "exit " + std::to_string(rc);
  fs::remove(out);
  return text;
}
}  // namespace

TEST(AnalysisFigures, MakeFiguresAndSweepFiguresWriteEveryPlot) {
  if (!python_has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib/h5py/numpy: figure scripts not tested";
  const fs::path d = fs::temp_directory_path() / ("hf_figures_" + std::to_string(getpid()));
  fs::create_directories(d);
  SyntheticRunSpec spec;
  spec.hopper = {6, 60, 12};
  spec.frames = 280;
  spec.flow.period = 0.05;
  write_periodic_run((d / "run.h5").string(), spec);
  AnalysisSettings s;
  s.axis_spacing = 0.1;
  s.grid_points = 80;
  s.probe_z = 6;
  s.max_lag = 0.15;
  s.sampler.sf_cutoff = 3;
  s.sampler.sf_sigma = 1;
  s.threads = 1;
  AnalysisResult r = analyze_run((d / "run.h5").string(), s);
  write_analysis_h5(r, (d / "analysis.h5").string());
  write_summary_json(r, (d / "summary.json").string());
  // A second "run" of the sweep: same analysis, another value of the varied key.
  fs::create_directories(d / "b");
  const std::string first_angle = r.run_config.at("hopper.angle");
  r.run_config["hopper.angle"] = "70";
  write_summary_json(r, (d / "b" / "summary.json").string());
  fs::copy_file(d / "analysis.h5", d / "b" / "analysis.h5");

  const std::string plots = std::string(HOPPERFLOW_SOURCE_DIR) + "/analysis/plots/";
  ASSERT_EQ(std::system(("/usr/bin/python3 " + plots + "make_figures.py " + (d / "analysis.h5").string() + " --out " +
                         (d / "figs").string() + " --formats png > /dev/null").c_str()),
            0);
  for (const char* name : {"discharge", "mean_maps", "std_maps", "spacetime_raw", "spacetime_normalised",
                           "autocorrelation_maps", "autocorrelation_profiles", "stacking", "cycle_speed",
                           "cycle_coordination", "stacked_lines", "arrival_maps", "cov_profiles"})
  {
    // PNG only here to keep the test short; the sweep below writes PDF through the same save().
    const fs::path p = d / "figs" / (std::string(name) + ".png");
    EXPECT_TRUE(fs::exists(p) && fs::file_size(p) > 1000) << p;
  }
  // No period at the probe (lags up to 0.02, shorter than T = 0.05): every figure that needs none is
  // still drawn, the four that need one are not, and the script says so.
  s.max_lag = 0.02;
  const AnalysisResult none = analyze_run((d / "run.h5").string(), s);
  ASSERT_EQ(none.summary_text.at("period_velocity_status"), "none");
  write_analysis_h5(none, (d / "none.h5").string());
  ASSERT_EQ(std::system(("/usr/bin/python3 " + plots + "make_figures.py " + (d / "none.h5").string() + " --out " +
                         (d / "figs_none").string() + " --formats png > /dev/null 2> " + (d / "none.txt").string()).c_str()),
            0);
  for (const char* name : {"discharge", "mean_maps", "std_maps", "spacetime_raw", "spacetime_normalised",
                           "autocorrelation_maps", "autocorrelation_profiles", "stacking", "cov_profiles"}) {
    const fs::path p = d / "figs_none" / (std::string(name) + ".png");
    EXPECT_TRUE(fs::exists(p) && fs::file_size(p) > 1000) << p;
  }
  for (const char* name : {"cycle_speed", "cycle_coordination", "stacked_lines", "arrival_maps"})
    EXPECT_FALSE(fs::exists(d / "figs_none" / (std::string(name) + ".png"))) << name;
  EXPECT_NE(read_text_file(d / "none.txt").find("no period found at the probe"), std::string::npos);

  ASSERT_EQ(std::system(("/usr/bin/python3 " + plots + "sweep_figures.py " + (d / "summary.json").string() + " " +
                         (d / "b" / "summary.json").string() + " --param hopper.angle --out " + (d / "sweep").string() +
                         " > /dev/null").c_str()),
            0);
  for (const char* name : {"sweep_four_panels.png", "sweep_four_panels.pdf", "sweep_cov_profiles.png"})
    EXPECT_TRUE(fs::exists(d / "sweep" / name)) << name;

  // Once the analysis files are gone (a study's committed points), the COV profiles come from the
  // summaries; summaries without them give the four panels alone.
  fs::remove(d / "analysis.h5");
  fs::remove(d / "b" / "analysis.h5");
  const std::string sweep_of_summaries = "/usr/bin/python3 " + plots + "sweep_figures.py " + (d / "summary.json").string() +
                                         " " + (d / "b" / "summary.json").string() + " --param hopper.angle --out ";
  ASSERT_EQ(std::system((sweep_of_summaries + (d / "from_summaries").string() + " > /dev/null").c_str()), 0);
  EXPECT_TRUE(fs::exists(d / "from_summaries" / "sweep_four_panels.png"));
  EXPECT_GT(fs::exists(d / "from_summaries" / "sweep_cov_profiles.png") ? fs::file_size(d / "from_summaries" / "sweep_cov_profiles.png") : 0, 1000u);
  r.datasets.erase("/axis/cov/speed");
  write_summary_json(r, (d / "b" / "summary.json").string());
  r.run_config["hopper.angle"] = first_angle;
  write_summary_json(r, (d / "summary.json").string());
  ASSERT_EQ(std::system((sweep_of_summaries + (d / "without").string() + " > /dev/null").c_str()), 0);
  EXPECT_TRUE(fs::exists(d / "without" / "sweep_four_panels.png"));
  EXPECT_FALSE(fs::exists(d / "without" / "sweep_cov_profiles.png"));
  fs::remove_all(d);
}

// The sweep figures draw the discharge rate and the period from zero, to 1.15 of the largest (two
// rates 0.2 % apart do not fill the panel as a trend), and each axial COV profile up to the lowest
// free surface of its window, the whole axis where none is known (tests/sweep_figure_ranges.py).
TEST(AnalysisFigures, SweepRateAndPeriodFromZeroProfilesUpToTheSurface) {
  if (!python_has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib/h5py/numpy: figure scripts not tested";
  EXPECT_EQ(output_of_plot_case("sweep_figure_ranges.py"),
            "rate 0 380.995\nperiod 0 0.78085\nprofile tops 5.5 10\nprofile tops 5.5 10\n");
}

// A sweep panel's one legend for its two y axes goes where it hides least of either axis' lines,
// markers and error bars (lower right first), segments between markers included
// (tests/sweep_legend_places.py has the cases).
TEST(AnalysisFigures, SweepLegendGoesWhereItHidesNoLineOfEitherAxis) {
  if (!python_has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib/h5py/numpy: figure scripts not tested";
  EXPECT_EQ(output_of_plot_case("sweep_legend_places.py"),
            "lower right\nlower left\nupper right\ncenter right\nlower right\nlower left\nlower right\nclear\n");
}
