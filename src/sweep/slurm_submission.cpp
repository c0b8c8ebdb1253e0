#include "sweep/slurm_submission.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "core/config.hpp"
#include "core/utc_time.hpp"
#include "sweep/child_process.hpp"
#include "sweep/sbatch.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {
// "0,2,5": the --array list of task ids.
std::string task_list(const std::vector<std::size_t>& tasks) {
  std::string s;
  for (std::size_t t : tasks) {
    if (!s.empty()) s += ',';
    s += std::to_string(t);
  }
  return s;
}

}  // namespace

void check_slurm_options(const SlurmOptions& o) {
  if (!o.partition.empty() && !std::regex_match(o.partition, std::regex("[A-Za-z0-9_.,-]+")))
    throw ConfigError("--partition '" + o.partition +
                      "': accepted: a partition name (letters, digits, _ . -; several separated by commas)");
  if (!o.time.empty()) {
    std::smatch m;
    const bool form = std::regex_match(o.time, m, std::regex("(?:([0-9]{1,4})-)?([0-9]{1,4}):([0-9]{2}):([0-9]{2})"));
    if (!form || std::stoi(m[3]) > 59 || std::stoi(m[4]) > 59 ||
        (m[1].str().empty() ? 0 : std::stoll(m[1])) + std::stoll(m[2]) + std::stoi(m[3]) + std::stoi(m[4]) == 0)
      throw ConfigError("--time '" + o.time +
                        "': accepted: HH:MM:SS or D-HH:MM:SS (minutes and seconds 00 to 59), more than zero");
  }
  const bool digits = !o.cpus_per_task.empty() && o.cpus_per_task.size() <= 3 &&
                      o.cpus_per_task.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoi(o.cpus_per_task) < 1 || std::stoi(o.cpus_per_task) > 256)
    throw ConfigError("--cpus-per-task '" + o.cpus_per_task +
                      "': accepted: a whole number from 1 to 256 (the threads of each point, run.threads' range)");
  // What the sweep sets itself: another value would break the array, its logs or its threads.
  const std::vector<std::pair<std::string, std::string>> own = {
      {"--array", "-a"}, {"--dependency", "-d"}, {"--output", "-o"}, {"--error", "-e"},
      {"--chdir", "-D"}, {"--cpus-per-task", "-c"}, {"--partition", "-p"}, {"--time", "-t"},
      {"--job-name", "-J"}, {"--wrap", ""}, {"--parsable", ""}};
  for (const auto& a : o.sbatch_args) {
    if (a.size() < 2 || a[0] != '-' || a.find_first_of(" \t\n") != std::string::npos)
      throw ConfigError("--sbatch-arg '" + a +
                        "': accepted: one sbatch option without spaces, e.g. --sbatch-arg=--mem=4G or "
                        "--sbatch-arg=--account=NAME");
    for (const auto& [lng, shrt] : own)
      if (a == lng || a.rfind(lng + "=", 0) == 0 || (!shrt.empty() && a.rfind(shrt, 0) == 0 && a.rfind("--", 0) != 0))
        throw ConfigError("--sbatch-arg '" + a + "': " + lng +
                          " is set by the sweep itself (use --partition, --time, --cpus-per-task, --only); accepted: "
                          "any other sbatch option");
  }
}

SlurmFiles slurm_files(const SweepPlan& plan) {
  const fs::path dir = fs::absolute(plan.out_root) / "slurm";
  return {dir.string(), (dir / "points.sbatch").string(), (dir / "table.sbatch").string(), (dir / "logs").string(),
          (dir / "submissions.log").string()};
}

std::string points_script(const SweepPlan& plan, const SlurmSweep& s, const SlurmOptions& o) {
  const SlurmFiles f = slurm_files(plan);
  const std::string tasks = task_list(s.tasks);
  std::string values;
  for (const auto& p : plan.points) {
    if (!values.empty()) values += ' ';
    values += shell_quoted(p.value);
  }
  std::ostringstream os;
  os << "#!/bin/bash\n"
     << "# The points of the sweep " << s.sweep_file << " (" << plan.key << "), one array task each: the point's\n"
     << "# `hopperflow run`, then its `hopperflow analyze` (`hopperflow sweep --point`; with --resume a finished\n"
     << "# point is skipped and an interrupted one continues from its checkpoint, bit for bit).\n"
     << "# Written by `hopperflow sweep --scheduler slurm`, which submitted it with `sbatch --parsable` and\n"
     << "# then " << f.table_script << " with --dependency=afterany:<this array's job id>.\n"
     << "# To submit both again by hand:\n"
     << "#   id=$(sbatch --parsable " << f.points_script << ") && sbatch --dependency=afterany:$id "
     << f.table_script << "\n"
     << "#SBATCH --job-name=" << sbatch_job_name(s.sweep_file) << "\n"
     << "#SBATCH --array=" << tasks << "\n"
     << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
     << "#SBATCH --output=" << f.logs << "/point-%A_%a.out\n"
     << sbatch_common_header(s.workdir, o) << "set -eu\n"
     << "# Threads per point come from the allocation (results do not depend on their number).\n"
     << "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}\n"
     << "values=(" << values << ")  # by array task id: the sweep file's values in order\n"
     << "exec " << shell_quoted(s.self) << " sweep " << shell_quoted(s.sweep_file) << " --point \"${values[$SLURM_ARRAY_TASK_ID]}\" --resume";
  if (s.skip_analysis) os << " --no-analysis";
  for (const auto& a : s.common_sets) os << " --set " << shell_quoted(a);
  os << " --set \"run.threads=$OMP_NUM_THREADS\"\n";
  return os.str();
}

std::string table_script(const SweepPlan& plan, const SlurmSweep& s, const SlurmOptions& o) {
  const SlurmFiles f = slurm_files(plan);
  std::ostringstream os;
  os << "#!/bin/bash\n"
     << "# The step after the points of the sweep " << s.sweep_file << ": the state of every point (a failed\n"
     << "# one is reported and makes this job fail) and the sweep figures from the finished ones. Submitted\n"
     << "# with --dependency=afterany on the array of " << f.points_script << ".\n"
     << "#SBATCH --job-name=" << sbatch_job_name(s.sweep_file) << "-table\n"
     << "#SBATCH --cpus-per-task=1\n"
     << "#SBATCH --output=" << f.logs << "/table-%j.out\n"
     << sbatch_common_header(s.workdir, o) << "set -eu\n"
     << "exec " << shell_quoted(s.self) << " sweep " << shell_quoted(s.sweep_file) << " --table-only";
  if (s.skip_analysis) os << " --no-analysis";
  if (!s.only.empty()) os << " --only " << shell_quoted(s.only);
  os << '\n';
  return os.str();
}

SlurmSubmission submit_slurm_sweep(const SweepPlan& plan, const SlurmSweep& s, const SlurmOptions& o, bool dry_run,
                                   std::ostream& out) {
  check_sbatch_word("the folder it is started from", s.workdir);
  check_sbatch_word("the output folder (sweep.out)", fs::absolute(plan.out_root).string());
  const SlurmFiles f = slurm_files(plan);
  fs::create_directories(f.logs);  // sbatch does not make the folder of --output; a task would fail unseen
  auto write = [](const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
  };
  if (!s.tasks.empty()) write(f.points_script, points_script(plan, s, o));
  write(f.table_script, table_script(plan, s, o));
  out << "wrote " << (s.tasks.empty() ? "" : f.points_script + ", ") << f.table_script << '\n';

  SlurmSubmission r;
  if (dry_run) {
    if (!s.tasks.empty()) out << "sbatch --parsable " << f.points_script << '\n';
    out << "sbatch --parsable " << (s.tasks.empty() ? "" : "--dependency=afterany:<array job id> ") << f.table_script
        << "\n(dry run: nothing submitted)\n";
    return r;
  }
  if (!s.tasks.empty()) r.array_job = submit_sbatch({"sbatch", "--parsable", f.points_script}, "points' array");
  try {
    std::vector<std::string> args = {"sbatch", "--parsable"};
    if (!r.array_job.empty()) args.push_back("--dependency=afterany:" + r.array_job);
    args.push_back(f.table_script);
    r.table_job = submit_sbatch(args, "table job");
  } catch (const std::exception& e) {
    if (!r.array_job.empty()) run_captured({"scancel", r.array_job});
    throw std::runtime_error(std::string(e.what()) +
                             (r.array_job.empty() ? "" : "\n(the array job " + r.array_job + " was cancelled)"));
  }
  const std::string tasks = task_list(s.tasks);
  std::ofstream(f.submissions, std::ios::app) << utc_now() << " array_job=" << (r.array_job.empty() ? "-" : r.array_job)
                                              << " tasks=" << (tasks.empty() ? "-" : tasks)
                                              << " table_job=" << r.table_job << '\n';
  return r;
}

}  // namespace hf
