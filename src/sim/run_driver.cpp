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
#include "io/grain_csv.hpp"
#include "io/io_error.hpp"
#include "io/run_file.hpp"
#include "io/xdmf.hpp"
#include "sim/discharge.hpp"
#include "sim/fill.hpp"
#include "sim/fill_state.hpp"
#include "sim/hopper_input_checks.hpp"
#include "sim/run_checkpoint.hpp"
#include "sim/sample.hpp"
#include "walls/hopper_walls.hpp"
#include "walls/plane_wall.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {

std::string with_suffix(const std::string& run_h5, const std::string& suffix) {
  fs::path p(run_h5);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

// Everything that shapes the trajectory (threads do not: the engine is thread-count independent).
std::string run_key(const Config& c) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& [k, v] : c.values()) {
    if (k == "run.threads") continue;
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

SimulationSettings settings_from_config(const Config& c) {
  SimulationSettings s;
  s.grain_law = {c.real("contact.kn"), c.real("contact.kt"), c.real("contact.damping_ratio"), c.real("contact.friction")};
  s.wall_law = s.grain_law;
  s.wall_law.friction = c.real("contact.wall_friction");
  s.dt = c.real("time.dt");
  s.gravity = c.vec3("world.gravity");
  s.skin = c.real("broadphase.skin");
  s.broadphase.strategy = c.str("broadphase.strategy");
  return s;
}

std::vector<double> parse_box(const std::string& v) {
  std::string s = v;
  for (char& ch : s)
    if (ch == ',') ch = ' ';
  std::istringstream in(s);
  std::vector<double> b(6);
  for (auto& x : b) in >> x;
  return b;
}

void add_world_walls(Simulation& sim, const Config& c, const std::optional<Hopper>& hopper) {
  const std::string walls = c.str("world.walls");
  if (walls == "hopper") {
    sim.add_wall(hopper->wall());
  } else if (walls == "box") {
    const auto b = parse_box(c.str("world.box"));
    sim.add_wall(std::make_unique<PlaneWall>("box_xmin", Vec3(b[0], 0, 0), Vec3(1, 0, 0)));
    sim.add_wall(std::make_unique<PlaneWall>("box_xmax", Vec3(b[3], 0, 0), Vec3(-1, 0, 0)));
    sim.add_wall(std::make_unique<PlaneWall>("box_ymin", Vec3(0, b[1], 0), Vec3(0, 1, 0)));
    sim.add_wall(std::make_unique<PlaneWall>("box_ymax", Vec3(0, b[4], 0), Vec3(0, -1, 0)));
    sim.add_wall(std::make_unique<PlaneWall>("box_zmin", Vec3(0, 0, b[2]), Vec3(0, 0, 1)));
    sim.add_wall(std::make_unique<PlaneWall>("box_zmax", Vec3(0, 0, b[5]), Vec3(0, 0, -1)));
  }
}

// Bounds for strategies that need a world box (sweep-and-prune): the hopper, or the grains, with room.
void set_world_bounds(SimulationSettings& s, const Particles& g, const std::optional<Hopper>& hopper, double depth) {
  Vec3 lo = Vec3::Constant(-10), hi = Vec3::Constant(10);
  for (const auto& x : g.position) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  if (hopper) {
    const double R = hopper->inlet_radius() + 5;
    lo = lo.cwiseMin(Vec3(-R, -R, -depth - 5));
    hi = hi.cwiseMax(Vec3(R, R, hopper->top() + 5));
  }
  s.broadphase.world_min = lo - Vec3::Constant(10);
  s.broadphase.world_max = hi + Vec3::Constant(10);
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
      throw ConfigError("config: sample.source = '" + src + "': no such file; accepted: 'generate' or a grain CSV");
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
    std::vector<std::size_t> line_of_grain;
    const Particles g = read_grain_csv(src, c.real("sample.density"), &line_of_grain);
    if (g.empty()) throw ConfigError("config: sample.source = '" + src + "': no grains in it; accepted: a grain CSV");
    if (hopper) check_grains_inside_hopper(c, *hopper, g, line_of_grain);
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

RunSummary run_simulation(const RunRequest& req) {
  const Config& c = req.config;
  check_run_inputs(c, req.resume);
  omp_set_num_threads(static_cast<int>(c.integer("run.threads")));
  RunSummary sum;
  const std::string out = c.str("output.file");
  sum.output = out;
  const std::string ckpt_path = checkpoint_path_for(out);
  const double density = c.real("sample.density");
  const bool hopper_walls = c.str("world.walls") == "hopper";
  std::optional<Hopper> hopper;
  if (hopper_walls) hopper = Hopper::from_config(c);
  const double depth = c.real("hopper.removal_depth");
  SimulationSettings settings = settings_from_config(c);
  if (hopper_walls) settings.removal_z = -depth;
  const std::string key = run_key(c);
  log_info(std::string("hopperflow ") + version() + ": run " + out + (req.resume ? " (resume)" : ""));

  // The discharge's checkpoint, or the fill's when the run stopped during its fill.
  std::optional<RunCheckpoint> ckpt, fill_ckpt;
  if (req.resume && fs::exists(ckpt_path)) {
    RunCheckpoint read = read_run_checkpoint(ckpt_path);
    if (read.config_key != key)
      throw ConfigError("config: --resume: the config differs from the one of the checkpoint '" + ckpt_path +
                        "' (every key but run.threads must match); accepted: the run's own config and --set values");
    if (read.stage == "fill") {
      if (fs::exists(out))
        throw ConfigError("config: output.file = '" + out + "': --resume found a checkpoint of the fill '" +
                          ckpt_path + "' beside a run file that the fill did not write; remove one of them");
      fill_ckpt = std::move(read);
    } else {
      if (!fs::exists(out)) throw ConfigError("config: output.file = '" + out + "': --resume needs the run file");
      ckpt = std::move(read);
    }
  } else if (req.resume && fs::exists(out)) {
    // Killed before its first checkpoint: starting over would delete the partial output, which
    // is the user's to delete (earlier results are never overwritten).
    throw ConfigError("config: output.file = '" + out + "': --resume found no checkpoint '" + ckpt_path +
                      "' to continue from; remove the run file (and run.xdmf) to start over, or choose another --out");
  } else if (!req.resume && fs::exists(ckpt_path)) {
    // A fill stopped under this very config continues even without --resume (a sweep restarts
    // points that have no run file that way): it ends in the same packing, bit for bit, sooner.
    try {
      RunCheckpoint read = read_run_checkpoint(ckpt_path);
      if (read.stage == "fill" && read.config_key == key) fill_ckpt = std::move(read);
    } catch (const IoError&) {
      // Not one to continue: the fill starts over and replaces it.
    }
  }

  std::map<std::string, std::string> provenance;
  Particles start;
  if (!ckpt) {
    const std::string src = c.str("sample.source");
    if (src != "generate") {
      start = read_grain_csv(src, density);
      log_info("sample: " + std::to_string(start.size()) + " grains from " + src + " (no fill)");
      provenance["sample.origin"] = src;
    } else {
      const std::string fill_path = fill_state_path(c);
      const std::string fkey = fill_key(c);
      std::optional<FillState> state = read_fill_state(fill_path, fkey, density);
      if (state) {
        sum.fill_reused = true;
        log_info("fill: reusing the settled packing " + fill_path + " (fill.key " + fkey + ")");
      } else {
        const SampleSpec spec = sample_spec_from_config(c);
        const Sample sample = draw_sample(spec);
        log_info("sample: " + std::to_string(spec.grains) + " grains, " + spec.distribution + ", seed " +
                 std::to_string(spec.seed) + ": realised mean " + fmt(sample.realised_mean) + ", COV " +
                 fmt(sample.realised_cov) + " (asked " + fmt(spec.cov) + "), diameters " + fmt(sample.min) + " .. " +
                 fmt(sample.max));
        FillSettings fs_ = fill_settings_from_config(c);
        SimulationSettings fset = settings;
        const auto t0 = std::chrono::steady_clock::now();
        FillProgress fp;
        if (req.progress)
          fp = [&](double t, double ke, std::size_t n, std::uint64_t steps) {
            RunProgress p;
            p.stage = "fill";
            p.time = t;
            p.end_time = fs_.max_time;
            p.grains = n;
            p.ke_per_grain = ke;
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            // The fill's own step count: its dt (fill.dt, maybe lowered) is not the discharge's.
            p.steps = steps;
            p.steps_per_second = wall > 0 ? steps / wall : 0;
            req.progress(p);
          };
        set_world_bounds(fset, Particles{}, hopper, depth);
        fset.broadphase.world_max.z() = std::max(fset.broadphase.world_max.z(), 20 * hopper->top());
        FillCheckpoints fck;
        fck.path = ckpt_path;
        fck.interval = c.real("output.checkpoint_interval");
        fck.config_key = key;
        fck.stop = req.stop;
        fck.resume_from = fill_ckpt ? &*fill_ckpt : nullptr;
        fs::create_directories(fs::absolute(ckpt_path).parent_path());
        FillResult fr = run_fill(sample.diameter, *hopper, density, fset, fs_, fp, fck);
        if (fr.interrupted) {
          sum.interrupted = true;
          sum.fill_steps = fr.steps;
          sum.fill_time = fr.time;
          sum.fill_wall_seconds = fr.wall_seconds;
          log_warning("interrupted during the fill at fill time " + fmt(fr.time) + ": checkpoint written to " +
                      ckpt_path + "; continue with --resume");
          return sum;
        }
        std::map<std::string, std::string> info = {
            {"fill.dt_used", fmt(fr.dt)},
            {"fill.time", fmt(fr.time)},
            {"fill.steps", std::to_string(fr.steps)},
            {"fill.ke_per_grain", fmt(fr.ke_per_grain)},
            {"fill.trimmed", std::to_string(fr.trimmed)},
            {"fill.pile_top", fmt(fr.pile_top)},
            {"fill.wall_seconds", fmt(fr.wall_seconds)},
            {"fill.sampled_grains", std::to_string(spec.grains)},
            {"fill.sampled_mean", fmt(sample.realised_mean)},
            {"fill.sampled_cov", fmt(sample.realised_cov)},
            {"fill.key", fkey},
        };
        fs::create_directories(fs::absolute(fill_path).parent_path());
        write_fill_state(fill_path, fkey, fr, info, density);
        // Every run starts from the file, so a reused fill and a fresh one are the same start.
        state = read_fill_state(fill_path, fkey, density);
        sum.fill_steps = fr.steps;
        sum.fill_time = fr.time;
        sum.fill_wall_seconds = fr.wall_seconds;
      }
      start = std::move(state->grains);
      provenance = state->info;
      provenance["fill.reused"] = sum.fill_reused ? "1" : "0";
      provenance["fill.state_file"] = fill_path;
    }
    std::vector<double> d(start.size());
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = 2 * start.radius[k];
    double mean = 0, cov = 0;
    diameter_statistics(d, mean, cov);
    provenance["sample.realised_mean"] = fmt(mean);
    provenance["sample.realised_cov"] = fmt(cov);
    provenance["sample.realised_grains"] = std::to_string(start.size());
    log_info("discharge: " + std::to_string(start.size()) + " grains, realised mean diameter " + fmt(mean) +
             ", COV " + fmt(cov));
  }

  // The discharge.
  const double dt = c.real("time.dt");
  OutputSchedule sched;
  sched.fine = steps_of(c, "output.interval", dt);
  sched.coarse = steps_of(c, "output.coarse_interval", dt);
  sched.window_start = static_cast<std::uint64_t>(std::llround(c.real("output.window_start") / dt));
  sched.window_end = static_cast<std::uint64_t>(std::llround(c.real("output.window_end") / dt));
  sched.discharge = steps_of(c, "output.discharge_interval", dt);
  sched.checkpoint = steps_of(c, "output.checkpoint_interval", dt);
  sched.end = static_cast<std::uint64_t>(std::llround(c.real("time.duration") / dt));

  std::unique_ptr<Simulation> sim;
  std::optional<RunFileWriter> writer;
  double initial_mass = 0;
  std::size_t initial_grains = 0;
  if (ckpt) {
    set_world_bounds(settings, ckpt->grains, hopper, depth);
    sim = make_simulation(std::move(ckpt->grains), settings, "time.dt", dt);
    add_world_walls(*sim, c, hopper);
    sim->restore(ckpt->state);
    initial_mass = ckpt->initial_mass;
    initial_grains = ckpt->initial_grains;
    writer.emplace(RunFileWriter::reopen_for_resume(out, static_cast<double>(ckpt->step) * dt));
    for (const auto& [k, v] : req.provenance) writer->append_provenance("resume." + k, v);
    log_info("resume: from step " + std::to_string(ckpt->step) + " (t = " + fmt(ckpt->step * dt) + ")");
  } else {
    set_world_bounds(settings, start, hopper, depth);
    initial_mass = start.total_mass();
    initial_grains = start.size();
    fs::create_directories(fs::absolute(out).parent_path());
    // A checkpoint here is the fill's (fill.h5 supersedes it) or one of an earlier run whose
    // run file is gone: a --resume must not take it for this run's.
    fs::remove(ckpt_path);
    provenance["run.initial_grains"] = std::to_string(initial_grains);
    provenance["run.initial_mass"] = fmt(initial_mass);
    provenance.insert(req.provenance.begin(), req.provenance.end());
    writer.emplace(out, c, start, provenance);
    sim = make_simulation(std::move(start), settings, "time.dt", dt);
    add_world_walls(*sim, c, hopper);
  }
  sum.initial_grains = initial_grains;
  sum.initial_mass = initial_mass;

  auto do_events = [&](std::uint64_t s) {
    const double t = static_cast<double>(s) * dt;
    if (sched.discharge_at(s)) {
      const DischargeCount dc = count_discharge(*sim);
      writer->append_discharge(t, dc.grains_passed, dc.mass_passed);
    }
    if (sched.frame_at(s)) {
      // Before the first step no contacts have been counted yet.
      const auto& coord = sim->coordination();
      if (coord.size() == sim->grains().size())
        writer->append_frame(t, sim->grains(), coord);
      else
        writer->append_frame(t, sim->grains(), std::vector<std::uint16_t>(sim->grains().size(), 0));
    }
  };
  // At any step: the checkpoint keeps what the pair list was built from, so taking one
  // changes nothing in the run and resuming from it continues bit for bit.
  auto checkpoint = [&](std::uint64_t s) {
    writer->flush();
    RunCheckpoint meta;
    meta.config_key = key;
    meta.step = s;
    meta.initial_mass = initial_mass;
    meta.initial_grains = initial_grains;
    write_run_checkpoint(ckpt_path, *sim, meta);
  };

  std::uint64_t s = sim->step_count();
  if (!ckpt) do_events(0);
  const auto t0 = std::chrono::steady_clock::now();
  double grain_steps = 0;
  const std::uint64_t chunk = 200;
  // The first report comes with the first chunk, so that a short or stopped discharge is seen.
  auto last_report = t0 - std::chrono::seconds(1);
  while (s < sched.end) {
    const std::uint64_t next = sched.next_event(s);
    while (s < next) {
      const std::uint64_t n = std::min(chunk, next - s);
      grain_steps += static_cast<double>(n) * static_cast<double>(sim->grains().size());
      sim->advance(n);
      s += n;
      if (req.stop && req.stop->load()) break;
      const auto now = std::chrono::steady_clock::now();
      if (req.progress && std::chrono::duration<double>(now - last_report).count() > 0.25) {
        last_report = now;
        const double wall = std::chrono::duration<double>(now - t0).count();
        RunProgress p;
        p.stage = "discharge";
        p.time = static_cast<double>(s) * dt;
        p.end_time = static_cast<double>(sched.end) * dt;
        p.steps = s - (ckpt ? ckpt->step : 0);
        p.steps_per_second = wall > 0 ? static_cast<double>(p.steps) / wall : 0;
        p.grains = sim->grains().size();
        p.eta_seconds = p.steps_per_second > 0 ? static_cast<double>(sched.end - s) / p.steps_per_second : -1;
        req.progress(p);
      }
    }
    if (req.stop && req.stop->load() && s < sched.end) {
      if (s == next) do_events(s);
      checkpoint(s);
      sum.interrupted = true;
      log_warning("interrupted at t = " + fmt(s * dt) + ": checkpoint written to " + ckpt_path +
                  "; continue with --resume");
      break;
    }
    do_events(s);
    if (sched.checkpoint_at(s)) checkpoint(s);
  }
  sum.discharge_wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.steps = s - (ckpt ? ckpt->step : 0);
  sum.grain_steps_per_second = sum.discharge_wall_seconds > 0 ? grain_steps / sum.discharge_wall_seconds : 0;
  const DischargeCount dc = count_discharge(*sim);
  sum.mass_passed = dc.mass_passed;
  sum.grains_left = sim->grains().size();
  writer->close();
  log_info("discharge: " + std::to_string(sum.steps) + " steps in " + fmt(sum.discharge_wall_seconds) + " s, " +
           fmt(sum.grain_steps_per_second) + " grain-steps/s; passed " + fmt(dc.grains_passed) + " grains (mass " +
           fmt(dc.mass_passed) + " of " + fmt(initial_mass) + "), " + std::to_string(sum.grains_left) +
           " grains alive; rebuilds " + std::to_string(sim->rebuild_count()));
  return sum;
}

}  // namespace hf
