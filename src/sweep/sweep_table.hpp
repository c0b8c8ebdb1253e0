#pragma once
// The step after a sweep's points, one code path for both schedulers: the local sweep takes it
// after its last point, and on Slurm it is the job that waits for the array
// (`hopperflow sweep SWEEP.ini --table-only`): the table of every point's state (a failed or
// unfinished point is reported there, not hidden), then the sweep figures
// (analysis/plots/sweep_figures.py) from the finished points' summary.json.
#include <iosfwd>
#include <vector>

#include "sweep/sweep_plan.hpp"

namespace hf {

struct SweepTableOptions {
  bool skip_analysis = false;  // the table only: no figures
  bool dry_run = false;        // print the figures command, run nothing, no table
  bool figures = true;         // false: the table only (a local sweep stopped by Ctrl-C)
};

// The number of problems: points not finished, plus one when the figures failed (0: all well).
int write_sweep_table(const SweepPlan& plan, const std::vector<const SweepPoint*>& points,
                      const SweepTableOptions& options, std::ostream& out);

}  // namespace hf
