#include "sweep/sbatch.hpp"

#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "core/config.hpp"
#include "sweep/child_process.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {
std::string first_word(const std::string& text) {
  std::string id = text.substr(0, text.find_first_of(";\n"));  // --parsable: "ID" or "ID;CLUSTER"
  while (!id.empty() && std::isspace(static_cast<unsigned char>(id.back()))) id.pop_back();
  return id;
}
}  // namespace

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void check_sbatch_word(const std::string& what, const std::string& value) {
  if (value.find_first_of(" \t\n\"'") != std::string::npos)
    throw ConfigError("--scheduler slurm: " + what + " '" + value +
                      "' has a space or quote, which #SBATCH lines cannot carry; accepted: a path without them");
}

std::string sbatch_job_name(const std::string& file) {
  std::string name = "hopperflow-" + fs::path(file).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return name;
}

std::string sbatch_common_header(const std::string& workdir, const SlurmOptions& o) {
  std::string h = "#SBATCH --chdir=" + workdir + "\n";
  if (!o.partition.empty()) h += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) h += "#SBATCH --time=" + o.time + "\n";
  for (const auto& a : o.sbatch_args) h += "#SBATCH " + a + "\n";
  return h;
}

std::string submit_sbatch(const std::vector<std::string>& args, const std::string& what) {
  const CapturedChild r = run_captured(args);
  const std::string id = first_word(r.out);
  if (r.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch of the " + what + " failed (exit " + std::to_string(r.exit_code) +
                             "): " + (r.err.empty() ? r.out : r.err));
  return id;
}

}  // namespace hf
