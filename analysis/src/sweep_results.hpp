#pragma once
// The result of a parametric series as a table, not a folder of runs: one row per finished point
// (series, varied key and value, its regime, every /summary number and text of its analysis.h5,
// the wall time of its run), written as OUT/table.csv and OUT/table.h5. table.h5 holds the same
// columns (/columns/<name>: float64 [n_points], text columns as string datasets' attributes of
// /points/<row>) and, per point, the full provenance: /points/<row> carries the run's /config,
// the analysis /settings and /provenance as attributes (config.*, settings.*, provenance.*).
// The regime is the analysis' own significance test at the probe ("periodic" when
// period_velocity_status is periodic, else "aperiodic"), not a threshold of the plotting script.
#include <map>
#include <string>
#include <vector>

#include "hdf5_util.hpp"

namespace hf::analysis {

struct SeriesPoint {
  std::string value;  // the varied key's value, as the sweep file gives it
  std::string dir;    // the point's folder: analysis.h5 (or summary.json), run.log
};

// One row: a point's series, key, value, its analysis' /summary, /config, /settings, /provenance.
struct TableRow {
  std::string series, key, value;
  std::map<std::string, std::string> summary, config, settings, provenance;
  double wall_seconds = 0;
  std::string regime() const;  // "periodic" when period_velocity_status is periodic, else "aperiodic"
};

// The rows of the points that have an analysis.h5, or else a summary.json (a point of an earlier
// session restored from the summaries committed with the study: scripts/restore_study_points.sh;
// its numbers carry summary.json's 12 digits, provenance.row_source says so, and its wall time is
// NaN without its run.log). The others are named on `missing`.
std::vector<TableRow> read_series_rows(const std::string& series, const std::string& key,
                                       const std::vector<SeriesPoint>& points, std::vector<std::string>* missing = nullptr);

// OUT/<stem>.csv and OUT/<stem>.h5 of these rows (the layout above; each /points/<row> also names
// its series and key); returns <stem>.h5 still open, for the caller's own attributes and groups.
H5Id write_table_files(const std::vector<TableRow>& rows, const std::string& out_dir, const std::string& stem);

// The series' OUT/table.csv and table.h5. Returns the number of rows written (points without
// analysis.h5 are left out and named on `missing`). Throws FileError when an analysis.h5 cannot be read.
std::size_t write_series_table(const std::string& series, const std::string& key, const std::vector<SeriesPoint>& points,
                               const std::string& out_dir, std::vector<std::string>* missing = nullptr);

// Wall time of a point's run from its run.log: every invocation's fill and discharge seconds.
double run_wall_seconds(const std::string& run_log);

// Whether the whole of `s` is a number (then in `v`): the table's test of a summary or config text.
bool is_number(const std::string& s, double& v);

}  // namespace hf::analysis
