#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "io/run_file.hpp"
#include "sim/discharge_observer.hpp"
#include "sim/output_schedule.hpp"

namespace hf {

// `hopperflow run` without the terminal: the stages sample -> fill (or a grain CSV)
// -> discharge, with output scheduling, checkpoints and resume.
//
// Files, all beside output.file (run.h5): run.xdmf, run.checkpoint.h5 (the latest
// checkpoint), fill.h5 (the settled packing, fill.state), and the log the caller
// writes. Nothing that exists is overwritten by a fresh run: it refuses before any
// work when run.h5 or run.xdmf exists (use --resume or another output).
struct RunProgress {
  std::string stage;         // "fill" or "discharge"
  double time = 0;           // simulated time of the stage
  double end_time = 0;       // the stage's end (fill: fill.max_time)
  double steps_per_second = 0;
  std::uint64_t steps = 0;   // steps of the stage done in this invocation
  std::size_t grains = 0;    // grains left (discharge) or in the fill
  double eta_seconds = -1;   // -1 when unknown
  double ke_per_grain = -1;  // fill only
  double ke_threshold = -1;  // fill only: it has settled once ke_per_grain is below this
};

// What an observer made by the driver may use: the run's config, its open run file (when
// `resumed`, its records are already cut to the checkpoint), the time step and the window.
struct ObserverContext {
  const Config& config;
  RunFileWriter& writer;
  bool resumed;
  double dt;
  WindowSchedule window;  // every output.interval in [output.window_start, output.window_end]
};
// Makes an observer of the discharge once the run file is open, or returns null when the config
// does not ask for it. The in-situ Eulerian sampler comes this way from the analysis library,
// which the engine does not depend on (the command line passes it).
using ObserverFactory = std::function<std::unique_ptr<DischargeObserver>(const ObserverContext& context)>;

struct RunRequest {
  Config config;
  bool resume = false;
  const std::atomic<bool>* stop = nullptr;  // set by SIGINT/SIGTERM: checkpoint and return
  std::function<void(const RunProgress&)> progress;
  std::vector<ObserverFactory> observers;   // after the discharge record and the frames
  // Extra /config attributes of the run file (e.g. slurm.job_id): written when the run file is
  // made; a resume adds each value to the attribute "resume.<key>" (one word per resume, in
  // order). Provenance only: not part of the config a resume must match.
  std::map<std::string, std::string> provenance;
};

struct RunSummary {
  bool interrupted = false;
  bool fill_reused = false;
  std::uint64_t fill_steps = 0;
  double fill_time = 0, fill_wall_seconds = 0;
  std::uint64_t steps = 0;           // discharge steps done in this invocation
  double discharge_wall_seconds = 0;
  double grain_steps_per_second = 0;
  std::size_t initial_grains = 0, grains_left = 0;
  double mass_passed = 0, initial_mass = 0;
  std::string output;
};

// Paths derived from output.file.
std::string checkpoint_path_for(const std::string& run_h5);
std::string log_path_for(const std::string& run_h5);

// The checks a fresh run or resume makes before writing anything (output free, mesh
// readable, source readable, ...). Throws ConfigError / IoError with the key and value.
void check_run_inputs(const Config& config, bool resume);

RunSummary run_simulation(const RunRequest& request);

}  // namespace hf
