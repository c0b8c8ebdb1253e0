#pragma once
// One point of a sweep, as the local sweep runs each of its points and as each Slurm array task
// runs its own (`hopperflow sweep SWEEP.ini --point VALUE`): the point's `hopperflow run`, then
// its `hopperflow analyze`, both children of this binary, with point.state and point.lock kept
// (sweep/point_marker.hpp) so that --status can tell how far it got from the files alone.
#include <iosfwd>
#include <string>
#include <vector>

#include "sweep/sweep_plan.hpp"

namespace hf {

struct PointRunOptions {
  std::string self;            // this executable
  bool resume = false;         // skip a finished point; continue a stopped one from its checkpoint
  bool skip_analysis = false;  // the run only
  bool dry_run = false;        // print the commands, run nothing
};

// Exit status of `hopperflow sweep --point` when another runner holds the point.
constexpr int kPointBusy = 75;

// 0 when the point is done (or was, with resume), else the exit status of the step that did
// not end well (130: stopped by SIGINT/SIGTERM, with a checkpoint), or kPointBusy. Each command
// is echoed to `echo` before it runs, and a point that does not end well is said there too.
int run_sweep_point(const SweepPlan& plan, const SweepPoint& point, const std::vector<std::string>& common_sets,
                    const PointRunOptions& options, std::ostream& echo);

}  // namespace hf
