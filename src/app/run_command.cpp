// hopperflow run CONFIG [--set section.key=value ...] [--resume] [--out DIR | --output FILE] [--quiet]
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/progress.hpp"
#include "core/config.hpp"
#include "core/log.hpp"
#include "io/io_error.hpp"
#include "in_situ_sampler.hpp"
#include "sim/run_driver.hpp"
#include "sim/watchdog.hpp"
#include "sweep/slurm_job.hpp"

namespace {

std::atomic<bool> g_stop{false};
// Not 2 (bad input): the input was accepted and the integration went wrong, which scripts and
// sweeps should tell apart.
constexpr int kExitBlowUp = 4;
extern "C" void on_signal(int) { g_stop.store(true); }

const char* kUsage =
    "usage: hopperflow run CONFIG [options]\n"
    "\n"
    "Fills the hopper with a generated sample (or takes grains from sample.source = PATH.csv),\n"
    "opens the outlet at t = 0 and integrates for time.duration, writing run.h5 + run.xdmf\n"
    "(frames, discharge curve, config), run.log and checkpoints beside output.file.\n"
    "\n"
    "options:\n"
    "  --set section.key=value  override one config key (repeatable; see the keys below)\n"
    "  --resume                 continue the run of output.file from its checkpoint\n"
    "                           (run.checkpoint.h5; same config and --set values)\n"
    "  --out DIR                write run.h5 (and the rest) into DIR (created); sets output.file\n"
    "  --output FILE            the run file itself; sets output.file\n"
    "  --quiet                  no progress line and no info messages on the terminal (run.log\n"
    "                           still has everything)\n"
    "  --help                   this text\n"
    "\n"
    "SIGINT/SIGTERM: the run (in its fill or its discharge) writes a checkpoint at the current\n"
    "step, closes its files and exits with status 130; --resume continues it bit for bit, as\n"
    "from the checkpoints written every output.checkpoint_interval (fill time in the fill).\n"
    "Under Slurm, run.log and run.h5's /config name the job: slurm.job_id, slurm.array_job_id,\n"
    "slurm.array_task_id (a resume adds resume.slurm.*); run.log gets a progress line every 30 s.\n"
    "Exit status 2: bad input (the message names the key, the value and what is accepted;\n"
    "nothing written before is overwritten). Exit status 4: the watchdog stopped a blown-up run\n"
    "(an overlap, a speed or a NaN beyond the watchdog.* limits; the message names the grain, its\n"
    "position and the step) and wrote the grains of that step to run.postmortem.h5 beside run.h5\n"
    "(.postmortem.2.h5, ... when that exists).\n\n";

struct Terminal {
  bool quiet = false;
  bool progress_shown = false;
  std::mutex mu;
  void clear_progress() {
    if (progress_shown) std::cerr << "\r\033[K";
    progress_shown = false;
  }
};


}  // namespace

int hf::app::run_main(int argc, char** argv) {
  std::string config_path, out_dir, out_file;
  std::vector<std::string> sets;
  bool resume = false;
  Terminal term;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&](const char* opt) -> std::string {
      if (a + 1 >= argc) {
        std::cerr << "hopperflow run: " << opt << " needs a value\n";
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage << hf::Config::help_text();
      return 0;
    } else if (arg == "--set") {
      sets.push_back(value("--set"));
    } else if (arg.rfind("--set=", 0) == 0) {
      sets.push_back(arg.substr(6));
    } else if (arg == "--resume") {
      resume = true;
    } else if (arg == "--out") {
      out_dir = value("--out");
    } else if (arg == "--output") {
      out_file = value("--output");
    } else if (arg == "--quiet") {
      term.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "hopperflow run: unknown option '" << arg << "' (--help lists them)\n";
      return 2;
    } else if (config_path.empty()) {
      config_path = arg;
    } else {
      std::cerr << "hopperflow run: one CONFIG only (got '" << config_path << "' and '" << arg << "')\n";
      return 2;
    }
  }
  if (config_path.empty()) {
    std::cerr << "hopperflow run: missing CONFIG\n\n" << kUsage;
    return 2;
  }
  if (!out_dir.empty() && !out_file.empty()) {
    std::cerr << "hopperflow run: --out and --output exclude each other\n";
    return 2;
  }
  if (!out_dir.empty()) sets.push_back("output.file=" + (std::filesystem::path(out_dir) / "run.h5").string());
  if (!out_file.empty()) sets.push_back("output.file=" + out_file);

  std::ofstream log_file;
  // The sink refers to log_file and term: detach it before they go (declared after them).
  struct SinkReset {
    ~SinkReset() { hf::set_log_sink(nullptr); }
  } sink_reset;
  hf::set_log_sink([&](hf::LogLevel level, const std::string& m) {
    std::lock_guard lock(term.mu);
    const char* tag = level == hf::LogLevel::Warning ? "warning: " : level == hf::LogLevel::Error ? "error: " : "";
    if (log_file) log_file << tag << m << '\n' << std::flush;
    if (level >= hf::LogLevel::Warning || (!term.quiet && level == hf::LogLevel::Info)) {
      term.clear_progress();
      std::cerr << tag << m << '\n';
    }
  });

  try {
    // A zero-byte config is a failed write or a wrong path far more often than a wish for every
    // default, and every default is the 50,000-grain reference run. (Config::load itself takes
    // one as the defaults.)
    std::error_code size_error;
    if (std::filesystem::file_size(config_path, size_error) == 0 && !size_error)
      throw hf::ConfigError("config: " + config_path +
                            ": the file is empty; accepted: an INI file of [section] key = value lines (for every "
                            "default, one of them, e.g. [run] threads = 2)");
    const hf::Config config = hf::Config::load(config_path, sets);
    hf::check_run_inputs(config, resume);
    const std::string out = config.str("output.file");
    std::filesystem::create_directories(std::filesystem::absolute(out).parent_path());
    log_file.open(hf::log_path_for(out), std::ios::app);
    if (!log_file) throw hf::IoError(hf::log_path_for(out) + ": cannot be opened for writing");
    log_file << "---- hopperflow run " << config_path;
    for (const auto& s : sets) log_file << " --set " << s;
    log_file << (resume ? " --resume" : "") << '\n';
    // Under Slurm: which job and array task ran (or continued) this run, here and in run.h5.
    const hf::SlurmJob job = hf::slurm_job_from_environment();
    if (job.in_slurm()) log_file << "slurm: " << job.text() << '\n';

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    hf::RunRequest req;
    req.config = config;
    req.resume = resume;
    req.stop = &g_stop;
    req.observers.push_back(&hf::analysis::make_in_situ_sampler);
    req.provenance = job.provenance();
    // One progress line per stage (src/app/progress.hpp: in place on a terminal), and the same
    // line in run.log every 30 s, where `hopperflow sweep --status` reads how far a run is.
    std::unique_ptr<hf::app::Progress> bar, logged;
    std::string bar_stage;
    req.progress = [&](const hf::RunProgress& p) {
      std::lock_guard lock(term.mu);
      if (!logged || bar_stage != p.stage) {
        if (bar) bar->finish();
        if (logged) logged->finish();
        // The fill ends once it has settled: fill.max_time is only its limit.
        const bool limit = p.ke_threshold >= 0;
        if (!term.quiet) bar = std::make_unique<hf::app::Progress>(p.stage, p.end_time, limit);
        logged = std::make_unique<hf::app::Progress>(p.stage, p.end_time, log_file, false, "progress: ", limit);
        bar_stage = p.stage;
      }
      const std::string detail = p.ke_threshold >= 0 ? hf::app::settling_detail(p.ke_per_grain, p.ke_threshold) : "";
      if (bar) bar->update(p.time, p.steps, p.grains, detail);
      logged->update(p.time, p.steps, p.grains, detail);
      term.progress_shown = bar && isatty(STDERR_FILENO);
    };
    const hf::RunSummary s = hf::run_simulation(req);
    {
      std::lock_guard lock(term.mu);
      if (bar) bar->finish();
      if (logged) logged->finish();
      term.progress_shown = false;
    }
    if (s.interrupted) return 130;
    if (!term.quiet) std::cerr << "wrote " << s.output << '\n';
    return 0;
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(term.mu);
      term.clear_progress();
    }
    std::string message = e.what();
    // HDF5 reports a full disk only as text from deep in its stack; what to do about it is ours.
    if (message.find(std::strerror(ENOSPC)) != std::string::npos)
      message += "\nthe output's disk is full: what the run wrote so far and its last checkpoints are kept; free "
                 "space, then continue with --resume";
    if (log_file) log_file << "\nerror: " << message << '\n';
    std::cerr << "hopperflow run: " << message << '\n';
    return dynamic_cast<const hf::BlowUp*>(&e) ? kExitBlowUp : 2;
  }
}
