#pragma once
// `hopperflow sweep SWEEP.ini --scheduler slurm`: one Slurm job array with a task per point
// (that point's run, then its analysis: `hopperflow sweep SWEEP.ini --point VALUE --resume`),
// and one job that waits for the whole array (--dependency=afterany, so it runs whether the
// tasks succeed or not) and writes the sweep table and figures (`hopperflow sweep SWEEP.ini
// --table-only`, the step the local sweep takes after its points). Both batch scripts are
// written into the sweep's output folder, OUT/slurm/, for the user to read and to submit again.
#include <iosfwd>
#include <string>
#include <vector>

#include "sweep/sweep_plan.hpp"

namespace hf {

struct SlurmOptions {
  std::string partition;                 // "": the cluster's default partition
  std::string time;                      // "": the partition's default limit; else HH:MM:SS or D-HH:MM:SS
  std::string cpus_per_task = "1";       // threads per point: run.threads = SLURM_CPUS_PER_TASK
  std::vector<std::string> sbatch_args;  // more #SBATCH options, e.g. --mem=4G, --account=NAME
};

// Throws ConfigError naming the option, the value and what is accepted.
void check_slurm_options(const SlurmOptions& options);

// What to submit.
struct SlurmSweep {
  std::string sweep_file;               // absolute
  std::string self;                     // this executable, absolute
  std::string workdir;                  // where the sweep was started: the jobs run there too
  std::vector<std::size_t> tasks;       // array task ids: indices of the points in plan.points
  std::vector<std::string> common_sets; // the sweep's --set assignments (not run.threads)
  bool skip_analysis = false;
  std::string only;                     // --only VALUE, passed on to the table job
};

struct SlurmFiles {
  std::string folder, points_script, table_script, logs, submissions;
};
SlurmFiles slurm_files(const SweepPlan& plan);

std::string points_script(const SweepPlan& plan, const SlurmSweep& sweep, const SlurmOptions& options);
std::string table_script(const SweepPlan& plan, const SlurmSweep& sweep, const SlurmOptions& options);

struct SlurmSubmission {
  std::string array_job;  // "" when every point was finished (only the table job then)
  std::string table_job;
};

// Writes both scripts, submits them with sbatch (dry_run: prints the sbatch commands instead)
// and appends the job ids to OUT/slurm/submissions.log. Throws std::runtime_error with sbatch's
// message when a submission fails; when only the table job's does, the array is cancelled
// first, so that nothing is left half-submitted.
SlurmSubmission submit_slurm_sweep(const SweepPlan& plan, const SlurmSweep& sweep, const SlurmOptions& options,
                                   bool dry_run, std::ostream& out);

}  // namespace hf
