#include "sim/run_driver.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "core/log.hpp"
#include "core/number_text.hpp"
#include "core/version.hpp"
#include "io/checkpoint.hpp"
#include "io/io_error.hpp"
#include "io/postmortem_file.hpp"
#include "io/run_file.hpp"
#include "io/xdmf.hpp"
#include "io/xdmf_vertex_index.hpp"
#include "sim/checkpoint_output.hpp"
#include "sim/discharge.hpp"
#include "sim/discharge_loop.hpp"
#include "sim/discharge_record.hpp"
#include "sim/frame_output.hpp"
#include "sim/grain_source.hpp"
#include "sim/hopper_input_checks.hpp"
#include "sim/output_schedule.hpp"
#include "sim/packing_overlap_check.hpp"
#include "sim/run_checkpoint.hpp"
#include "sim/run_settings.hpp"
#include "sim/sample.hpp"
#include "sim/start_packing.hpp"
#include "walls/hopper_walls.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {

std::string with_suffix(const std::string& run_h5, const std::string& suffix) {
  fs::path p(run_h5);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

// Threads do not shape the trajectory (the engine is thread-count independent), nor do the
// watchdog's limits (they only read it): a run may be resumed with others of either.
bool shapes_trajectory(const std::string& key) { return key != "run.threads" && key.rfind("watchdog.", 0) != 0; }

// Everything that shapes the trajectory.
std::string run_key(const Config& c) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& [k, v] : c.values()) {
    if (!shapes_trajectory(k)) continue;
    for (unsigned char ch : k + "=" + v + "\n") h = (h ^ ch) * 1099511628211ull;
  }
  std::ostringstream os;
  os << std::hex << h;
  return os.str();
}

std::uint64_t steps_of(const Config& c, const std::string& key, double dt) {
  const double v = c.real(key);
  return static_cast<std::uint64_t>(std::max(1.0, std::llround(v / dt) * 1.0));
}

// Full frames in the window, unless in-situ sampling takes their place (output.window_frames).
bool window_frames_on(const Config& c) {
  const std::string v = c.str("output.window_frames");
  return v == "auto" ? c.str("output.eulerian") != "on" : v == "on";
}

std::unique_ptr<Simulation> make_simulation(Particles grains, SimulationSettings s, const std::string& dt_key,
                                            double dt) {
  try {
    return std::make_unique<Simulation>(std::move(grains), s);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("config: " + dt_key + " = '" + fmt(dt) + "': " + e.what() + "; accepted: a smaller time step");
  }
}

}  // namespace

std::string checkpoint_path_for(const std::string& run_h5) { return with_suffix(run_h5, ".checkpoint.h5"); }
std::string log_path_for(const std::string& run_h5) { return with_suffix(run_h5, ".log"); }

void check_run_inputs(const Config& c, bool resume) {
  const std::string out = c.str("output.file");
  if (out.empty()) throw ConfigError("config: output.file = '': accepted: a file path such as run.h5");
  if (!resume) {
    for (const std::string& p : {out, xdmf_path_for(out)})
      if (fs::exists(p))
        throw ConfigError("config: output.file = '" + out + "': '" + p +
                          "' exists and is not overwritten; accepted: a new path (--out DIR, --output FILE), or "
                          "--resume to continue that run");
  }
  std::optional<Hopper> hopper;
  if (c.str("world.walls") == "hopper") hopper = Hopper::from_config(c);
  const std::string src = c.str("sample.source");
  if (src != "generate") {
    if (!fs::is_regular_file(src))
      throw ConfigError("config: sample.source = '" + src +
                        "': no such file; accepted: 'generate', a grain CSV or a packing file (*.h5, as fill.h5)");
  } else {
    if (c.str("world.walls") != "hopper")
      throw ConfigError("config: world.walls = '" + c.str("world.walls") +
                        "' with sample.source = generate: generated samples are filled into the hopper; accepted: "
                        "world.walls = hopper, or sample.source = PATH.csv");
  }
  // The discharge's time step against the lightest grain, before any (long) fill.
  double d_min = 0;
  if (src == "generate") {
    const Sample sample = draw_sample(sample_spec_from_config(c));
    d_min = sample.min;
    check_hopper_admits_grains(c, *hopper, sample.max);
  } else {
    GrainSource source;
    try {
      source = read_grain_source(src, c.real("sample.density"));
    } catch (const IoError& e) {
      // A grain CSV's messages name its file and line already; HDF5's do not say what was wanted.
      if (fs::path(src).extension() != ".h5") throw;
      throw ConfigError("config: sample.source = '" + src + "': " + e.what() +
                        "; accepted: a packing file (*.h5 with /grains/diameter, position, velocity, "
                        "angular_velocity, as fill.h5) or a grain CSV");
    }
    const Particles& g = source.grains;
    if (g.empty())
      throw ConfigError("config: sample.source = '" + src + "': no grains in it; accepted: a grain CSV or packing file");
    check_grains_apart(c, g, source.record);
    if (hopper) check_grains_inside_hopper(c, *hopper, g, source.record);
    d_min = 2 * *std::min_element(g.radius.begin(), g.radius.end());
  }
  Particles lightest;
  lightest.add(Vec3::Zero(), d_min, c.real("sample.density"));
  const SimulationSettings s = settings_from_config(c);
  const double limit = Simulation::stable_time_step(lightest, s.grain_law, s.wall_law);
  if (c.real("time.dt") > limit)
    throw ConfigError("config: time.dt = '" + c.str("time.dt") + "': beyond the stability limit " + fmt(limit) +
                      " of the lightest grain (diameter " + fmt(d_min) + ") with contact.kn/kt; accepted: (0, " +
                      fmt(limit) + "]");
}

namespace {

// The run file's /config holds every value of `c` that shapes the trajectory (as in run_key).
bool written_with(const std::string& run_h5, const Config& c) {
  std::map<std::string, std::string> written;
  try {
    written = RunFileReader(run_h5).config();
  } catch (const IoError&) {
    return false;
  }
  for (const auto& [k, v] : c.values()) {
    if (!shapes_trajectory(k)) continue;
    const auto it = written.find(k);
    if (it == written.end() || it->second != v) return false;
  }
  return true;
}

struct ResumePoint {
  std::optional<RunCheckpoint> discharge, fill;
};

// The discharge's checkpoint, or the fill's when the run stopped during its fill.
ResumePoint find_resume_point(const Config& c, bool resume, const std::string& ckpt_path, const std::string& key) {
  const std::string out = c.str("output.file");
  ResumePoint rp;
  if (resume && checkpoint_exists(ckpt_path)) {
    RunCheckpoint read = read_sound_run_checkpoint(ckpt_path);
    if (read.config_key != key)
      throw ConfigError("config: --resume: the config differs from the one of the checkpoint '" + ckpt_path +
                        "' (every key but run.threads must match); accepted: the run's own config and --set values");
    if (read.stage == "fill") {
      if (fs::exists(out))
        throw ConfigError("config: output.file = '" + out + "': --resume found a checkpoint of the fill '" +
                          ckpt_path + "' beside a run file that the fill did not write; remove one of them");
      rp.fill = std::move(read);
    } else {
      if (!fs::exists(out)) throw ConfigError("config: output.file = '" + out + "': --resume needs the run file");
      rp.discharge = std::move(read);
    }
  } else if (resume && fs::exists(out)) {
    // Killed between the discharge's start (which removes the fill's checkpoint) and its first
    // checkpoint. A run file of this very config is what the discharge will write again, bit for
    // bit, from the fill's packing: it starts over. Any other file is the user's, never replaced.
    if (!written_with(out, c))
      throw ConfigError("config: output.file = '" + out + "': --resume found no checkpoint '" + ckpt_path +
                        "' and a run file not written with this config (or unreadable); remove the run file (and run.xdmf) to start over, or "
                        "choose another --out");
    log_warning(out + ": no checkpoint of its discharge yet (stopped before the first): the discharge starts over");
    const std::string xdmf = xdmf_path_for(out);
    for (const std::string& p : {out, xdmf, vertex_index_path_for(xdmf)}) fs::remove(p);
  } else if (!resume && checkpoint_exists(ckpt_path)) {
    // A fill stopped under this very config continues even without --resume (a sweep restarts
    // points that have no run file that way): it ends in the same packing, bit for bit, sooner.
    try {
      RunCheckpoint read = read_sound_run_checkpoint(ckpt_path);
      if (read.stage == "fill" && read.config_key == key) rp.fill = std::move(read);
    } catch (const IoError&) {
      // Not one to continue: the fill starts over and replaces it.
    }
  }
  return rp;
}

// The engine and the run file of the discharge, fresh from the start packing or from its checkpoint.
struct Discharge {
  std::unique_ptr<Simulation> sim;
  std::optional<RunFileWriter> writer;
  double initial_mass = 0;
  std::size_t initial_grains = 0;
};

Discharge open_discharge(const Config& c, SimulationSettings settings, const Hopper* hopper,
                         std::optional<RunCheckpoint>& ckpt, StartPacking* start, const std::string& ckpt_path,
                         const std::map<std::string, std::string>& extra_provenance) {
  const std::string out = c.str("output.file");
  const double dt = c.real("time.dt"), depth = c.real("hopper.removal_depth");
  Discharge d;
  if (ckpt) {
    set_world_bounds(settings, ckpt->grains, hopper, depth);
    d.sim = make_simulation(std::move(ckpt->grains), settings, "time.dt", dt);
    add_world_walls(*d.sim, c, hopper);
    d.sim->restore(ckpt->state);
    d.initial_mass = ckpt->initial_mass;
    d.initial_grains = ckpt->initial_grains;
    d.writer.emplace(RunFileWriter::reopen_for_resume(out, static_cast<double>(ckpt->step) * dt));
    for (const auto& [k, v] : extra_provenance) d.writer->append_provenance("resume." + k, v);
    log_info("resume: from step " + std::to_string(ckpt->step) + " (t = " + fmt(ckpt->step * dt) + ")");
    return d;
  }
  set_world_bounds(settings, start->grains, hopper, depth);
  d.initial_mass = start->grains.total_mass();
  d.initial_grains = start->grains.size();
  fs::create_directories(fs::absolute(out).parent_path());
  // A checkpoint here is the fill's (fill.h5 supersedes it) or one of an earlier run whose
  // run file is gone: a --resume must not take it for this run's.
  remove_checkpoints(ckpt_path);
  start->provenance["run.initial_grains"] = std::to_string(d.initial_grains);
  start->provenance["run.initial_mass"] = fmt(d.initial_mass);
  start->provenance.insert(extra_provenance.begin(), extra_provenance.end());
  d.writer.emplace(out, c, start->grains, start->provenance);
  d.sim = make_simulation(std::move(start->grains), settings, "time.dt", dt);
  add_world_walls(*d.sim, c, hopper);
  return d;
}

// Leaves the grains of the step the watchdog stopped at beside the run file, then stops the run
// with the watchdog's message and where the frame went.
[[noreturn]] void stop_at_blow_up(BlowUp& e, const Config& c, const std::map<std::string, std::string>& provenance) {
  std::string where;
  try {
    where = "; post-mortem frame written to " +
            write_postmortem(c.str("output.file"), c, provenance, e.grains,
                             {e.stage, e.reason, e.what(), e.step, e.time});
  } catch (const IoError& io) {
    where = std::string("; no post-mortem frame: ") + io.what();
  }
  throw BlowUp(e.what() + where, e.reason, std::move(e.grains), e.step, e.time, e.stage);
}

}  // namespace

RunSummary run_simulation(const RunRequest& req) {
  const Config& c = req.config;
  check_run_inputs(c, req.resume);
  omp_set_num_threads(static_cast<int>(c.integer("run.threads")));
  RunSummary sum;
  const std::string out = c.str("output.file");
  sum.output = out;
  const std::string ckpt_path = checkpoint_path_for(out);
  std::optional<Hopper> hopper;
  if (c.str("world.walls") == "hopper") hopper = Hopper::from_config(c);
  const Hopper* hop = hopper ? &*hopper : nullptr;
  SimulationSettings settings = settings_from_config(c);
  if (hop) settings.removal_z = -c.real("hopper.removal_depth");
  settings.watchdog.stage = "discharge";
  settings.watchdog.drop_length = discharge_drop_length(c, hop);
  const std::string key = run_key(c);
  log_info(std::string("hopperflow ") + version() + ": run " + out + (req.resume ? " (resume)" : ""));

  // sample -> fill (or the grain source), unless the discharge resumes from its checkpoint.
  ResumePoint rp = find_resume_point(c, req.resume, ckpt_path, key);
  std::optional<StartPacking> start;
  if (!rp.discharge) {
    try {
      start = prepare_start({c, hop, settings, ckpt_path, key, rp.fill ? &*rp.fill : nullptr, req});
    } catch (BlowUp& e) {
      stop_at_blow_up(e, c, req.provenance);
    }
    sum.fill_reused = start->fill_reused;
    sum.fill_steps = start->fill_steps;
    sum.fill_time = start->fill_time;
    sum.fill_wall_seconds = start->fill_wall_seconds;
    if (start->interrupted) {
      sum.interrupted = true;
      return sum;
    }
  }

  // The discharge, watched by its outputs.
  Discharge d = open_discharge(c, settings, hop, rp.discharge, start ? &*start : nullptr, ckpt_path, req.provenance);
  sum.initial_grains = d.initial_grains;
  sum.initial_mass = d.initial_mass;
  const double dt = c.real("time.dt");
  const std::uint64_t end = static_cast<std::uint64_t>(std::llround(c.real("time.duration") / dt));
  WindowSchedule window;
  window.fine = steps_of(c, "output.interval", dt);
  window.window_start = static_cast<std::uint64_t>(std::llround(c.real("output.window_start") / dt));
  window.window_end = static_cast<std::uint64_t>(std::llround(c.real("output.window_end") / dt));
  FrameSchedule frames{window, steps_of(c, "output.coarse_interval", dt), window_frames_on(c)};
  DischargeRecord record(*d.writer, {steps_of(c, "output.discharge_interval", dt), end}, dt);
  FrameOutput frame_output(*d.writer, frames, dt);
  std::vector<DischargeObserver*> outputs = {&record, &frame_output};
  std::vector<std::unique_ptr<DischargeObserver>> extra;
  const ObserverContext context{c, *d.writer, rp.discharge.has_value(), dt, window};
  for (const auto& make : req.observers)
    if (auto o = make(context)) outputs.push_back(extra.emplace_back(std::move(o)).get());
  if (c.str("output.eulerian") == "on" && extra.empty())
    throw ConfigError("config: output.eulerian = 'on': this program has no in-situ sampler; accepted: off");
  RunCheckpoint meta;
  meta.config_key = key;
  meta.initial_mass = d.initial_mass;
  meta.initial_grains = d.initial_grains;
  CheckpointOutput checkpoints(*d.writer, ckpt_path, steps_of(c, "output.checkpoint_interval", dt), end, meta);

  const std::uint64_t first = d.sim->step_count();
  std::function<void(std::uint64_t, double)> progress;
  if (req.progress)
    progress = [&](std::uint64_t s, double rate) {
      RunProgress p;
      p.stage = "discharge";
      p.time = static_cast<double>(s) * dt;
      p.end_time = static_cast<double>(end) * dt;
      p.steps = s - first;
      p.steps_per_second = rate;
      p.grains = d.sim->grains().size();
      p.eta_seconds = rate > 0 ? static_cast<double>(end - s) / rate : -1;
      req.progress(p);
    };
  DischargeLoopResult loop;
  try {
    loop = run_discharge_loop(*d.sim, end, outputs, checkpoints, !rp.discharge, req.stop, progress);
  } catch (BlowUp& e) {
    // The run file keeps every frame written before; it is closed as after an interruption.
    d.writer->close();
    stop_at_blow_up(e, c, start ? start->provenance : req.provenance);
  }
  if (loop.interrupted) {
    sum.interrupted = true;
    log_warning("interrupted at t = " + fmt(d.sim->step_count() * dt) + ": checkpoint written to " + ckpt_path +
                "; continue with --resume");
  }

  sum.discharge_wall_seconds = loop.wall_seconds;
  sum.steps = loop.steps;
  sum.grain_steps_per_second = loop.wall_seconds > 0 ? loop.grain_steps / loop.wall_seconds : 0;
  const DischargeCount dc = count_discharge(*d.sim);
  sum.mass_passed = dc.mass_passed;
  sum.grains_left = d.sim->grains().size();
  d.writer->close();
  log_info("discharge: " + std::to_string(sum.steps) + " steps in " + fmt(sum.discharge_wall_seconds) + " s, " +
           fmt(sum.grain_steps_per_second) + " grain-steps/s; passed " + fmt(dc.grains_passed) + " grains (mass " +
           fmt(dc.mass_passed) + " of " + fmt(d.initial_mass) + "), " + std::to_string(sum.grains_left) +
           " grains alive; rebuilds " + std::to_string(d.sim->rebuild_count()) + "; largest overlap " +
           fmt(d.sim->stats().largest_overlap_fraction) + " of the smaller radius at the watchdog's checks");
  return sum;
}

}  // namespace hf
