// analysis/plots/study_figures.py on a synthetic study table and fit: a regime figure per series
// and the fit figure appear; a table or fit it cannot read as a study's is refused (non-zero
// exit, a message naming the file and what is wrong) and nothing is drawn.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "command_output.hpp"
#include "read_text_file.hpp"
#include "study_table.hpp"
#include "synthetic_study.hpp"
#include "temp_dir.hpp"

namespace {
namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

CommandOutput figures(const fs::path& table, const fs::path& fit, const fs::path& out) {
  return command_output("/usr/bin/python3 " + std::string(HOPPERFLOW_SOURCE_DIR) + "/analysis/plots/study_figures.py --table '" +
                        table.string() + "' --fit '" + fit.string() + "' --out '" + out.string() + "'");
}
}  // namespace

TEST(StudyFigures, ARegimeFigurePerSeriesAndTheFitFigureFromTheTableAndFitOnly) {
  TempDir dir("study_figures");
  write_small_study_points(dir.path);
  const auto p = [&](const std::string& s) { return (dir.path / s).string(); };
  hf::analysis::write_study_table({{"stiffness", "contact.kn", {{"1e4", p("out_stiffness/contact.kn=1e4")},
                                                               {"4e4", p("out_stiffness/contact.kn=4e4")}}},
                                   {"height", "hopper.height", {{"7", p("out_height/hopper.height=7")},
                                                                {"11", p("out_height/hopper.height=11")}}}},
                                  p("out"));
  const CommandOutput r = figures(dir.path / "out" / "study_table.csv", dir.path / "out" / "period_fit.json", dir.path / "figs");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"regime_stiffness.png", "regime_stiffness.pdf", "regime_height.png", "period_fit.png", "period_fit.pdf"})
    EXPECT_TRUE(fs::exists(dir.path / "figs" / f) && fs::file_size(dir.path / "figs" / f) > 1000) << f;

  // Three periodic points: fitted with 0 degrees of freedom, drawn without error bars. A refused
  // fit draws no fit figure, says why, and still draws the regimes.
  std::ofstream(dir.path / "refused.json") << "{\"status\": \"refused\", \"refusal\": \"2 usable points\"}\n";
  const CommandOutput refused = figures(dir.path / "out" / "study_table.csv", dir.path / "refused.json", dir.path / "figs2");
  EXPECT_EQ(refused.code, 0) << refused.out;
  EXPECT_TRUE(has(refused.out, "period fit refused (2 usable points): no period_fit figure")) << refused.out;
  EXPECT_TRUE(fs::exists(dir.path / "figs2" / "regime_height.png"));
  EXPECT_FALSE(fs::exists(dir.path / "figs2" / "period_fit.png"));
}

TEST(StudyFigures, InputThatIsNotAStudysTableOrFitIsRefusedAndNothingIsDrawn) {
  TempDir dir("study_figures_bad");
  const std::string header = "series,key,value,regime,wall_seconds,band_velocity,max_autocorrelation_velocity,"
                             "peak_lag_velocity,period_velocity\n";
  auto file = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.path / name) << text;
    return dir.path / name;
  };
  const fs::path good_table = file("good.csv", header + "height,hopper.height,7,periodic,1,0.1,0.6,0.5,0.5\n");
  const fs::path good_fit = file("fit.json", "{\"status\": \"refused\", \"refusal\": \"x\"}");
  const std::vector<std::tuple<fs::path, fs::path, std::string>> cases = {
      {file("no_band.csv", "series,key,value,regime\nheight,hopper.height,7,periodic\n"), good_fit, "no column 'max_autocorrelation_velocity', 'band_velocity'"},
      {file("regime.csv", header + "height,hopper.height,7,maybe,1,0.1,0.6,0.5,0.5\n"), good_fit,
       "line 2: regime 'maybe'; accepted: periodic, aperiodic"},
      {file("value.csv", header + "height,hopper.height,tall,periodic,1,0.1,0.6,0.5,0.5\n"), good_fit,
       "line 2 value: 'tall' is not a number"},
      {file("empty.csv", header), good_fit, "no rows"},
      {dir.path / "missing.csv", good_fit, "missing.csv: cannot be read"},
      {good_table, file("status.json", "{\"status\": \"done\"}"), "status 'done'; accepted: fitted, refused"},
      {good_table, file("no_a.json", "{\"status\": \"fitted\", \"b\": 1, \"c\": 1, \"used\": []}"), "without 'a'"},
      {good_table, file("broken.json", "{"), "not JSON"},
  };
  for (const auto& [table, fit, words] : cases) {
    const CommandOutput r = figures(table, fit, dir.path / "figs");
    EXPECT_NE(r.code, 0) << table << " " << fit;
    EXPECT_TRUE(has(r.out, words)) << "'" << words << "' not in\n" << r.out;
    EXPECT_FALSE(fs::exists(dir.path / "figs")) << table << " " << fit << " drew";
  }
}
