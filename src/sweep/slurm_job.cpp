#include "sweep/slurm_job.hpp"

#include <cstdlib>

namespace hf {

namespace {
std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}
}  // namespace

SlurmJob slurm_job_from_environment() {
  return {env("SLURM_JOB_ID"), env("SLURM_ARRAY_JOB_ID"), env("SLURM_ARRAY_TASK_ID")};
}

std::map<std::string, std::string> SlurmJob::provenance() const {
  std::map<std::string, std::string> p;
  if (!job_id.empty()) p["slurm.job_id"] = job_id;
  if (!array_job_id.empty()) p["slurm.array_job_id"] = array_job_id;
  if (!array_task_id.empty()) p["slurm.array_task_id"] = array_task_id;
  return p;
}

std::string SlurmJob::text() const {
  std::string s;
  for (const auto& [k, v] : provenance()) s += (s.empty() ? "" : ", ") + k + " = " + v;
  return s;
}

}  // namespace hf
