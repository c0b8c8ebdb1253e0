#pragma once
// The step after all series of the study (`hopperflow study`): every series' rows in one table,
// OUT/study_table.csv and study_table.h5 (the layout of a series' table, sweep_results.hpp, each
// row keeping its series, key and value), and the period's dependence on k_n and H fitted over
// the series that vary contact.kn and hopper.height (period_power_law.hpp), written into
// study_table.h5 (/period_fit) and OUT/period_fit.json. k_n and H of every point are read from
// its run's own config, so that the stiffness series' H and the height series' k_n are what the
// runs used, not what a file claims.
#include <string>
#include <vector>

#include "period_power_law.hpp"
#include "sweep_results.hpp"

namespace hf::analysis {

// The series whose periodic points enter the fit, by the key they vary.
constexpr const char* kStiffnessKey = "contact.kn";
constexpr const char* kHeightKey = "hopper.height";

struct StudySeries {
  std::string name;  // the series file's stem, e.g. "stiffness"
  std::string key;   // the key it varies
  std::vector<SeriesPoint> points;
};

struct StudyTable {
  std::size_t rows = 0;
  std::vector<std::string> missing;  // "series key=value" of each point without analysis.h5
  PeriodPowerLaw fit;
};

// The fit's candidates: the rows of the series varying kStiffnessKey or kHeightKey.
std::vector<PeriodPoint> period_points(const std::vector<TableRow>& rows);

// Throws FileError when an analysis.h5 cannot be read or an output cannot be written.
StudyTable write_study_table(const std::vector<StudySeries>& series, const std::string& out_dir);

}  // namespace hf::analysis
