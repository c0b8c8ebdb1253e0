#pragma once
// `hopperflow study STUDY.ini --scheduler slurm`: every series is submitted as `hopperflow sweep
// --scheduler slurm` submits it (its array and its table job), and one study job waits for all
// the series' table jobs (--dependency=afterany, so it runs however they end; each table job
// itself waits for its array) and takes the study step (`hopperflow study STUDY.ini
// --table-only`). Its batch script and logs are in the study's output folder, OUT/slurm/.
#include <iosfwd>
#include <string>
#include <vector>

#include "sweep/slurm_submission.hpp"

namespace hf {

struct SlurmStudy {
  std::string study_file;               // absolute
  std::string self;                     // this executable, absolute
  std::string workdir;                  // where the study was started: the job runs there too
  std::vector<std::string> table_jobs;  // the series' table jobs' ids ("<table job id>" placeholders in a dry run)
};

struct StudySlurmFiles {
  std::string folder, script, logs, submissions;
};
StudySlurmFiles study_slurm_files(const std::string& out_root);

std::string study_script(const std::string& out_root, const SlurmStudy& study, const SlurmOptions& options);

// Writes the script and submits it after the table jobs (dry_run: prints the sbatch command);
// returns the job id ("" in a dry run). Throws std::runtime_error with sbatch's message.
std::string submit_slurm_study(const std::string& out_root, const SlurmStudy& study, const SlurmOptions& options,
                               bool dry_run, std::ostream& out);

}  // namespace hf
