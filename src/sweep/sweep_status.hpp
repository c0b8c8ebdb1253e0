#pragma once
// The state of each point of a sweep, told from the files in its folder alone, so that it
// holds whichever scheduler ran the point and after a crash of anything (the runner, the run,
// the node, Slurm itself). In this order:
//
//   running      point.lock is held: the point's runner or one of its children lives
//                (sweep/point_marker.hpp). Progress: run.log's last "progress:" line.
//   finished     summary.json exists (with --no-analysis: point.state says the run finished).
//   failed       point.state says a step ended with an error: its exit status and the last line
//                of that step's log (run.log, or analyze.log for the analysis).
//   interrupted  point.state says a step was stopped by a signal (Ctrl-C, scancel, a time
//                limit: the run wrote a checkpoint and exited 130), or says "running" with the
//                lock free (the runner was killed outright) and there is something to continue
//                from (run.checkpoint.h5, or a finished run whose analysis was cut off).
//                Resubmitting with --resume continues it.
//   failed       also: killed outright before its first checkpoint with run.h5 written (a
//                resume has nothing to start from), or files of a run without point.state
//                (`hopperflow run` by hand, an older sweep) and no checkpoint.
//   not started  none of these files.
#include <string>
#include <vector>

#include "sweep/sweep_plan.hpp"

namespace hf {

enum class PointState { NotStarted, Running, Interrupted, Failed, Finished };

struct PointStatus {
  PointState state = PointState::NotStarted;
  std::string detail;  // progress, exit status and last log line, what a resubmission does
};

const char* state_name(PointState state);  // "not started", "running", ...

// What a point's runner and the sweep's --resume count as done: summary.json, or with
// --no-analysis the run finished (point.state).
bool point_finished(const SweepPoint& point, bool skip_analysis);

PointStatus point_status(const SweepPoint& point, bool skip_analysis = false);

// One line per point (its value, state and detail), then the counts of each state.
std::string status_table(const SweepPlan& plan, const std::vector<const SweepPoint*>& points,
                         const std::vector<PointStatus>& statuses);

}  // namespace hf
