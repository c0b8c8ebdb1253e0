#pragma once
// What the tests on the local Slurm cluster (scripts/slurm_local.sh, started by the ctest fixture
// slurm_cluster, named by SLURM_CONF) ask of it: whether it is up, when jobs have ended, and
// Slurm's own record of a job's tasks.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "command_output.hpp"
#include "read_text_file.hpp"

namespace slurm_test {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

inline bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// "" when Slurm's commands reach an idle node; else why not.
inline std::string slurm_problem() {
  if (!std::getenv("SLURM_CONF"))
    return "SLURM_CONF is not set: run this test through ctest, whose fixture slurm_cluster starts "
           "scripts/slurm_local.sh and sets it";
  const CommandOutput r = command_output("sinfo -h -o %T");
  if (r.code != 0 || !(has(r.out, "idle") || has(r.out, "mixed")))
    return "sinfo (SLURM_CONF=" + std::string(std::getenv("SLURM_CONF")) + ") says: exit " + std::to_string(r.code) +
           ", '" + r.out + "'; see the output of the test slurm_cluster_start";
  return "";
}

inline std::string field(const std::string& text, const std::string& pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : "";
}

// Waits until none of the jobs is pending or running any more; false after `seconds`.
inline bool wait_until_done(const std::string& jobs, int seconds) {
  const auto end = Clock::now() + std::chrono::seconds(seconds);
  while (Clock::now() < end) {
    const CommandOutput q = command_output("squeue -h -j " + jobs);
    if (q.code == 0 && q.out.find_first_not_of(" \n") == std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return false;
}

inline bool wait_for_files(const std::vector<fs::path>& files, int seconds) {
  const auto end = Clock::now() + std::chrono::seconds(seconds);
  while (Clock::now() < end) {
    if (std::all_of(files.begin(), files.end(), [](const auto& f) { return fs::exists(f); })) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// Slurm's record of each task of an array (or of one job): ArrayTaskId (or "") -> its fields.
inline std::map<std::string, std::map<std::string, std::string>> job_records(const std::string& job) {
  std::map<std::string, std::map<std::string, std::string>> out;
  const CommandOutput r = command_output("scontrol show job " + job);
  std::size_t at = 0;
  while (at < r.out.size()) {
    const std::size_t end = std::min(r.out.find("\n\n", at), r.out.size());
    const std::string record = r.out.substr(at, end - at);
    at = end + 2;
    if (!has(record, "JobId=")) continue;
    std::map<std::string, std::string> f;
    for (const char* k : {"JobId", "ArrayTaskId", "JobState", "StartTime", "EndTime", "ExitCode"})
      f[k] = field(record, std::string("\\b") + k + "=(\\S+)");
    out[f["ArrayTaskId"]] = f;
  }
  return out;
}

// The job ids a point's run.log names, one line per invocation under Slurm.
struct SlurmLine {
  std::string array_job, task, job;
};
inline std::vector<SlurmLine> slurm_lines(const fs::path& point) {
  static const std::regex line("slurm: slurm\\.array_job_id = ([0-9]+), slurm\\.array_task_id = ([0-9]+), "
                               "slurm\\.job_id = ([0-9]+)");
  const std::string log = read_text_file(point / "run.log");
  std::vector<SlurmLine> out;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1].str(), (*it)[2].str(), (*it)[3].str()});
  return out;
}

}  // namespace slurm_test
