#include "sim/fill.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/log.hpp"
#include "core/number_text.hpp"
#include "io/io_error.hpp"
#include "sim/pile_measure.hpp"

namespace hf {

namespace {
double fastest_speed(const Particles& g) {
  double v2 = 0;
  for (const Vec3& v : g.velocity) v2 = std::max(v2, v.squaredNorm());
  return std::sqrt(v2);
}
}  // namespace

FillSettings fill_settings_from_config(const Config& c) {
  FillSettings f;
  f.dt = c.real("fill.dt");
  f.damping = c.real("fill.damping");
  f.ke_threshold = c.real("fill.ke_threshold");
  f.max_time = c.real("fill.max_time");
  return f;
}

Particles place_in_hopper(const std::vector<double>& diameter, const Hopper& hopper, double density,
                          double& lattice_top) {
  const std::size_t n = diameter.size();
  double d_max = 0, solid = 0;
  for (double d : diameter) {
    d_max = std::max(d_max, d);
    solid += std::numbers::pi / 6 * d * d * d;
  }
  // Random close packing (0.64) is the densest a random pile gets.
  if (solid > 0.64 * hopper.volume()) {
    const double per_grain = solid / std::max<std::size_t>(n, 1);
    throw ConfigError("config: sample.grains = '" + std::to_string(n) + "': the grains' solid volume " + fmt(solid) +
                      " exceeds 0.64 of the hopper's volume " + fmt(hopper.volume()) +
                      "; accepted: at most about " + std::to_string(static_cast<long long>(0.64 * hopper.volume() / per_grain)) +
                      " grains for this hopper and sample (or raise hopper.height)");
  }
  // FCC lattice, nearest neighbours s apart (s > d_max: no overlaps), cube side a = s sqrt 2.
  const double s = kFillLatticeSpacing * d_max, a = s * std::numbers::sqrt2, clearance = kFillLatticeClearance * d_max;
  const double R = hopper.inlet_radius();
  const int half = static_cast<int>(std::ceil(R / a)) + 1;
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  Particles p;
  std::size_t placed = 0;
  lattice_top = 0;
  // Layers of half a cell: z = clearance + k a / 2; within a layer by y then x.
  for (int k = 0; placed < n; ++k) {
    const double z = clearance + 0.5 * a * k;
    if (k > 100000) throw ConfigError("config: hopper: no room found for the grains (lattice of spacing " + fmt(s) + ")");
    const int sub = k % 2;
    for (int j = -half; j <= half && placed < n; ++j)
      for (int i = -half; i <= half && placed < n; ++i)
        for (const Vec3& b : basis) {
          if ((b.z() > 0) != (sub == 1)) continue;
          const Vec3 x((i + b.x()) * a, (j + b.y()) * a, z);
          if (!hopper.holds(x, clearance)) continue;
          p.add(x, diameter[placed], density);
          ++placed;
          lattice_top = std::max(lattice_top, z);
          if (placed == n) break;
        }
  }
  return p;
}

FillResult run_fill(const std::vector<double>& diameter, const Hopper& hopper, double density,
                    SimulationSettings settings, const FillSettings& fill, const FillProgress& progress,
                    const FillCheckpoints& checkpoints) {
  const auto t0 = std::chrono::steady_clock::now();
  double lattice_top = 0;
  Particles grains = place_in_hopper(diameter, hopper, density, lattice_top);
  double d_max = 0;
  for (double d : diameter) d_max = std::max(d_max, d);

  FillResult r;
  const double limit = Simulation::stable_time_step(grains, settings.grain_law, settings.wall_law);
  r.dt = fill.dt;
  if (r.dt > 0.5 * limit) {
    r.dt = 0.5 * limit;
    log_warning("fill: fill.dt = " + fmt(fill.dt) + " is beyond half the stability limit " + fmt(limit) +
                " of the lightest grain; filling with dt = " + fmt(r.dt));
  }
  settings.dt = r.dt;
  settings.drag = fill.damping;
  settings.removal_z = -std::numeric_limits<double>::infinity();
  // From the lattice at rest, on a resume too: the limit of the uninterrupted fill.
  settings.watchdog.stage = "fill";
  settings.watchdog.drop_length =
      std::sqrt(8 * hopper.inlet_radius() * hopper.inlet_radius() + std::pow(lattice_top + d_max, 2));
  derive_speed_limit(settings.watchdog, grains, settings.gravity.norm());
  const std::size_t n = grains.size();
  log_info("fill: " + std::to_string(n) + " grains on an FCC lattice up to z = " + fmt(lattice_top) +
           " (hopper inlet at " + fmt(hopper.top()) + "), dt " + fmt(r.dt) + ", drag " + fmt(fill.damping));

  const RunCheckpoint* resume = checkpoints.resume_from;
  if (resume && resume->grains.size() != n)
    throw IoError(checkpoints.path + ": fill checkpoint of " + std::to_string(resume->grains.size()) +
                  " grains for a fill of " + std::to_string(n));
  // The lattice is placed again on a resume: lattice_top decides the walls and the landing time.
  Simulation sim(resume ? resume->grains : std::move(grains), settings);
  sim.add_wall(hopper.wall());
  sim.add_wall(Hopper::plug());
  if (lattice_top + d_max > hopper.top()) sim.add_wall(hopper.extension(lattice_top + 2 * d_max + 1));
  const double earlier_wall_seconds = resume ? resume->wall_seconds : 0;
  if (resume) {
    sim.restore(resume->state);
    log_info("fill: resuming from the checkpoint at step " + std::to_string(sim.step_count()) + " (fill time " +
             fmt(sim.time()) + ")");
  }
  auto wall_seconds = [&] {
    return earlier_wall_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto checkpoint_now = [&] {
    RunCheckpoint meta;
    meta.stage = "fill";
    meta.config_key = checkpoints.config_key;
    meta.step = sim.step_count();
    meta.initial_grains = n;
    meta.wall_seconds = wall_seconds();
    write_run_checkpoint(checkpoints.path, sim, meta);
  };
  const bool checkpointing = !checkpoints.path.empty();
  const std::uint64_t checkpoint_every =
      checkpointing ? std::max<std::uint64_t>(1, std::llround(checkpoints.interval / r.dt)) : 0;

  // Do not judge the energy before the highest grain can have landed (all start at rest).
  const double g = settings.gravity.norm();
  const std::uint64_t history_every =
      std::max<std::uint64_t>(1, std::llround(0.25 / (r.dt * static_cast<double>(fill.check_every))));
  const double t_land = std::sqrt(2 * (lattice_top + d_max) / std::max(g, 1e-300));
  // Energy checks every check_every steps and checkpoints every checkpoint_every, both counted
  // from step 0, so a resumed fill checks where the uninterrupted one does. At a step with both,
  // the check comes first: a checkpoint holds a step whose events are done.
  for (;;) {
    const std::uint64_t s = sim.step_count();
    std::uint64_t next = (s / fill.check_every + 1) * fill.check_every;
    if (checkpointing) next = std::min(next, (s / checkpoint_every + 1) * checkpoint_every);
    sim.advance(next - s);
    if (next % fill.check_every == 0) {
      r.ke_per_grain = sim.grains().kinetic_energy() / static_cast<double>(n);
      if (progress) progress(sim.time(), r.ke_per_grain, n, sim.step_count());
      // The settling history, about every 0.25 of fill time: what the criterion waits for.
      if ((next / fill.check_every) % history_every == 0)
        log_info("fill: t = " + fmt(sim.time()) + ", kinetic energy per grain " + fmt(r.ke_per_grain) +
                 ", fastest grain " + fmt(fastest_speed(sim.grains())));
      if (sim.time() > t_land && r.ke_per_grain < fill.ke_threshold) break;
      if (sim.time() > fill.max_time)
        throw ConfigError("config: fill.max_time = '" + fmt(fill.max_time) +
                          "': the packing did not settle (kinetic energy per grain " + fmt(r.ke_per_grain) +
                          " > fill.ke_threshold " + fmt(fill.ke_threshold) +
                          "); accepted: a longer time, or raise fill.damping / fill.ke_threshold");
    }
    const bool stop = checkpointing && checkpoints.stop && checkpoints.stop->load();
    if (checkpointing && (stop || next % checkpoint_every == 0)) checkpoint_now();
    if (stop) {
      r.interrupted = true;
      r.time = sim.time();
      r.steps = sim.step_count();
      r.wall_seconds = wall_seconds();
      return r;
    }
  }
  r.time = sim.time();
  r.steps = sim.step_count();

  // Trim to the inlet and re-number in id (sampling) order.
  const Particles& s = sim.grains();
  std::vector<std::uint32_t> order(s.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return s.id[x] < s.id[y]; });
  for (std::size_t k = 0; k < s.size(); ++k) r.pile_top = std::max(r.pile_top, s.position[k].z() + s.radius[k]);
  const PileMeasure pile = measure_pile(s, hopper);
  r.solid_fraction = pile.solid_fraction;
  r.surface = pile.surface;
  for (auto k : order) {
    if (s.position[k].z() + s.radius[k] > hopper.top()) {
      ++r.trimmed;
      continue;
    }
    r.grains.add(s.position[k], 2 * s.radius[k], density, s.velocity[k], s.angular_velocity[k]);
  }
  r.wall_seconds = wall_seconds();
  log_info("fill: settled after " + fmt(r.time) + " time units (" + std::to_string(r.steps) + " steps, " +
           fmt(r.wall_seconds) + " s), kinetic energy per grain " + fmt(r.ke_per_grain) + "; pile top " +
           fmt(r.pile_top) + ", " + std::to_string(r.trimmed) + " grains above the inlet z = " + fmt(hopper.top()) +
           " removed, " + std::to_string(r.grains.size()) + " left; solid fraction " + fmt(r.solid_fraction) +
           " in 0.1 H..0.8 H, surface " + fmt(r.surface) + " (median of " + std::to_string(pile.columns) +
           " columns), fastest grain " + fmt(fastest_speed(s)) + "; largest overlap " +
           fmt(sim.stats().largest_overlap_fraction) + " of the smaller radius at the watchdog's checks");
  if (r.pile_top < hopper.top() - 2 * d_max)
    log_warning("fill: the settled pile ends at z = " + fmt(r.pile_top) + ", below the inlet hopper.height = " +
                fmt(hopper.top()) + ": more grains (sample.grains) would fill the hopper to its inlet");
  return r;
}

}  // namespace hf
