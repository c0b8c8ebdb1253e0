#pragma once
// A study file (configs/sweeps/README.md, "The whole study"): the series of the study, each a
// sweep file, and the study's own output folder, in one [study] section:
//
//   [study]
//   series = cov.ini outlet.ini angle.ini   # sweep files, relative to this file
//   out    = runs/study                     # study_table.csv/.h5, period_fit.json, figures/
//
// Each series keeps its own output folder (its sweep.out) and runs as `hopperflow sweep` runs it.
#include <string>
#include <vector>

#include "sweep/sweep_plan.hpp"

namespace hf {

struct StudySeries {
  std::string name;  // the sweep file's stem: the series' name in the study table
  std::string file;  // the sweep file, as found from the study file
  SweepPlan plan;
};

struct StudyPlan {
  std::string out_root;
  std::vector<StudySeries> series;
};

// Throws ConfigError naming the study file and the key or series that is missing, malformed,
// listed twice, or shares its output folder with another series or the study; two series that
// vary contact.kn (or hopper.height) are refused too, as the period fit takes one of each.
StudyPlan read_study_plan(const std::string& path);

}  // namespace hf
