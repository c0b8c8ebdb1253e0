#include "sweep/slurm_study.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/utc_time.hpp"
#include "sweep/sbatch.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {
// "afterany:12:15:18"
std::string dependency(const std::vector<std::string>& jobs) {
  std::string d = "afterany";
  for (const auto& j : jobs) d += ":" + j;
  return d;
}
}  // namespace

StudySlurmFiles study_slurm_files(const std::string& out_root) {
  const fs::path dir = fs::absolute(out_root) / "slurm";
  return {dir.string(), (dir / "study.sbatch").string(), (dir / "logs").string(), (dir / "submissions.log").string()};
}

std::string study_script(const std::string& out_root, const SlurmStudy& s, const SlurmOptions& o) {
  const StudySlurmFiles f = study_slurm_files(out_root);
  std::ostringstream os;
  os << "#!/bin/bash\n"
     << "# The study step of " << s.study_file << ": every series' rows in study_table.csv and .h5, the\n"
     << "# period fit (period_fit.json) and the study figures, from the points that finished. Submitted\n"
     << "# by `hopperflow study --scheduler slurm` with --dependency=afterany on every series' table job.\n"
     << "#SBATCH --job-name=" << sbatch_job_name(s.study_file) << "-study\n"
     << "#SBATCH --cpus-per-task=1\n"
     << "#SBATCH --output=" << f.logs << "/study-%j.out\n"
     << sbatch_common_header(s.workdir, o) << "set -eu\n"
     << "exec " << shell_quoted(s.self) << " study " << shell_quoted(s.study_file) << " --table-only\n";
  return os.str();
}

std::string submit_slurm_study(const std::string& out_root, const SlurmStudy& s, const SlurmOptions& o, bool dry_run,
                               std::ostream& out) {
  check_sbatch_word("the study's output folder (study.out)", fs::absolute(out_root).string());
  const StudySlurmFiles f = study_slurm_files(out_root);
  fs::create_directories(f.logs);  // sbatch does not make the folder of --output
  std::ofstream(f.script) << study_script(out_root, s, o);
  fs::permissions(f.script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  out << "wrote " << f.script << '\n';
  const std::string dep = "--dependency=" + dependency(s.table_jobs);
  if (dry_run) {
    out << "sbatch --parsable " << dep << ' ' << f.script << "\n(dry run: nothing submitted)\n";
    return "";
  }
  const std::string id = submit_sbatch({"sbatch", "--parsable", dep, f.script}, "study job");
  std::ofstream(f.submissions, std::ios::app) << utc_now() << " study_job=" << id << " after=" << dependency(s.table_jobs)
                                              << '\n';
  return id;
}

}  // namespace hf
