#pragma once
// What the sweep's and the study's Slurm jobs share: quoting for the batch scripts, the #SBATCH
// lines every job of theirs carries, and one submission with sbatch --parsable.
#include <string>
#include <vector>

#include "sweep/slurm_submission.hpp"

namespace hf {

// One word for bash, whatever it holds.
std::string shell_quoted(const std::string& s);

// Throws ConfigError when `value` has a space or quote: #SBATCH lines are read without a shell.
void check_sbatch_word(const std::string& what, const std::string& value);

// "hopperflow-<stem>" with what a job name cannot hold replaced by '_'.
std::string sbatch_job_name(const std::string& file);

// The #SBATCH lines of every job: --chdir=workdir, the partition, the time, the extra options.
std::string sbatch_common_header(const std::string& workdir, const SlurmOptions& options);

// Submits and returns the job id; throws std::runtime_error with sbatch's message (naming `what`).
std::string submit_sbatch(const std::vector<std::string>& args, const std::string& what);

}  // namespace hf
