#include "study_table.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "period_fit_output.hpp"

namespace hf::analysis {
namespace {

namespace fs = std::filesystem;

// A number of a row's text map; NaN when absent or not a number.
double number_of(const std::map<std::string, std::string>& m, const std::string& key) {
  const auto it = m.find(key);
  double v = NAN;
  return it != m.end() && is_number(it->second, v) ? v : NAN;
}

// What decides a run's trajectory and its analysis: its config without where it writes and how
// many threads it uses (the results do not depend on them).
std::map<std::string, std::string> run_identity(const std::map<std::string, std::string>& config) {
  std::map<std::string, std::string> id = config;
  id.erase("output.file");
  id.erase("run.threads");
  return id;
}

}  // namespace

std::vector<PeriodPoint> period_points(const std::vector<TableRow>& rows) {
  std::vector<PeriodPoint> pts;
  std::vector<std::pair<std::map<std::string, std::string>, std::string>> seen;  // run identity, label
  for (const auto& r : rows) {
    if (r.key != kStiffnessKey && r.key != kHeightKey) continue;
    const auto status = r.summary.find("period_velocity_status");
    PeriodPoint p{r.series + " " + r.key + "=" + r.value, number_of(r.config, kStiffnessKey),
                  number_of(r.config, kHeightKey), number_of(r.summary, "period_velocity"),
                  status == r.summary.end() ? "" : status->second, ""};
    const auto id = run_identity(r.config);
    const auto same = std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == id; });
    if (same != seen.end())
      p.same_run_as = same->second;
    else
      seen.emplace_back(id, p.label);
    pts.push_back(std::move(p));
  }
  return pts;
}

StudyTable write_study_table(const std::vector<StudySeries>& series, const std::string& out_dir) {
  std::vector<TableRow> rows;
  StudyTable t;
  for (const auto& s : series) {
    std::vector<std::string> missing;
    for (auto& r : read_series_rows(s.name, s.key, s.points, &missing)) rows.push_back(std::move(r));
    for (const auto& v : missing) t.missing.push_back(s.name + " " + s.key + "=" + v);
  }
  t.rows = rows.size();
  t.fit = fit_period_power_law(period_points(rows));
  const H5Id file = write_table_files(rows, out_dir, "study_table");
  write_period_fit_h5(file, t.fit);
  const fs::path json = fs::path(out_dir) / "period_fit.json";
  std::ofstream os(json);
  os << period_fit_json(t.fit);
  if (!os) throw FileError(json.string() + ": cannot be written");
  return t;
}

}  // namespace hf::analysis
