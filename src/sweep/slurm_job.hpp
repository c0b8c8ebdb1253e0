#pragma once
// The Slurm job a process runs in, as Slurm tells every job's processes through their
// environment (SLURM_JOB_ID, SLURM_ARRAY_JOB_ID, SLURM_ARRAY_TASK_ID). Provenance only: it never
// changes what a run computes, nor which checkpoint a run may resume from.
#include <map>
#include <string>

namespace hf {

struct SlurmJob {
  std::string job_id;         // this task's own job id ("" outside Slurm)
  std::string array_job_id;   // the array's job id ("" when not an array task)
  std::string array_task_id;  // the task's index in the array

  bool in_slurm() const { return !job_id.empty(); }
  // /config attributes of run.h5: slurm.job_id, slurm.array_job_id, slurm.array_task_id (those set).
  std::map<std::string, std::string> provenance() const;
  // "slurm.job_id = 12, slurm.array_job_id = 10, slurm.array_task_id = 2" ("" outside Slurm).
  std::string text() const;
};

SlurmJob slurm_job_from_environment();

}  // namespace hf
