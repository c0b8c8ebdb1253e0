#pragma once
// What `hopperflow sweep` does with one series and `hopperflow study` with each of its series,
// in one place so that both commands run, check, submit and tabulate a series alike: the options
// they share (with their checks), the check of every point before any starts, the points run
// here one after the other, the submission to Slurm, and the series' table step.
#include <boost/program_options.hpp>
#include <iosfwd>
#include <string>
#include <vector>

#include "sweep/slurm_submission.hpp"
#include "sweep/sweep_plan.hpp"
#include "sweep/sweep_point.hpp"
#include "sweep/sweep_table.hpp"

namespace hf::app {

// The options both commands take, with the same meaning.
struct SchedulingOptions {
  std::string scheduler = "local";
  bool dry_run = false, resume = false, status = false, table_only = false;
  std::vector<std::string> extra_sets;  // --set: for every run
  SlurmOptions slurm;
};

// The help of the options whose steps differ between the commands.
struct SchedulingHelp {
  std::string scheduler, status, table_only;
};

// --dry-run, --resume, --set, --scheduler, --status, --table-only into `opts`, then the Slurm
// options (--partition, --time, --cpus-per-task, --sbatch-arg) as a group of their own.
void add_scheduling_options(boost::program_options::options_description& opts, SchedulingOptions& o,
                            const SchedulingHelp& help);

// The command line with "--sbatch-arg --mem=4G" as one token: program_options takes a next
// token that starts with '-' for an option, not for the value.
std::vector<std::string> joined_sbatch_args(int argc, char** argv);

// Parses `hopperflow COMMAND FILE [options]` into vm (and FILE into `file`): -1 to go on, else the
// exit status to return: 0 after --help (the options, then `footer`), 2 after a parse error.
int parse_command_line(int argc, char** argv, const std::string& command,
                       const boost::program_options::options_description& opts, std::string& file,
                       const std::string& footer, boost::program_options::variables_map& vm);

// The checks of the shared options that need no file: "" when they are fine, else the refusal
// naming the option, its value and what is accepted.
std::string scheduling_refusal(const boost::program_options::variables_map& vm, const SchedulingOptions& o);

// The --set assignments of each point's run: the common ones, and on Slurm the threads of its allocation.
std::vector<std::string> run_sets(const SchedulingOptions& o);

// Which of `selected` will run or be submitted (indices into plan.points), each checked as its
// run will check it (its config and, unless `one_point`, the run's own input checks; a point
// another runner holds is refused): a bad combination found at point 5 would otherwise come after
// hours of points 1-4. With resume, finished points are left out. Throws ConfigError naming the point.
std::vector<std::size_t> points_to_run(const SweepPlan& plan, const std::vector<const SweepPoint*>& selected,
                                       const std::vector<std::string>& sets, bool resume, bool skip_analysis,
                                       bool dry_run, bool one_point);

// The series' step after its points: the state of each point and the figures (sweep_table.hpp),
// then OUT/table.csv and table.h5 (analysis/src/sweep_results.hpp). The number of problems.
int series_table_step(const std::string& series, const SweepPlan& plan, const std::vector<const SweepPoint*>& points,
                      const SweepTableOptions& options, std::ostream& out);

// The points here, one after the other (a stop signal ends the series after the running point,
// which checkpoints), then series_table_step (without figures when stopped). The number of problems.
int run_series_here(const std::string& series, const SweepPlan& plan, const std::vector<const SweepPoint*>& points,
                    const std::vector<std::string>& common_sets, const PointRunOptions& run, std::ostream& out);

// The series' points `tasks` as an array and its table job (sweep/slurm_submission.hpp), with
// lines saying what was submitted. Throws std::runtime_error when a submission fails.
SlurmSubmission submit_series(const std::string& sweep_file, const SweepPlan& plan, const SlurmSweep& job,
                              const SlurmOptions& slurm, bool dry_run, std::ostream& out);

}  // namespace hf::app
