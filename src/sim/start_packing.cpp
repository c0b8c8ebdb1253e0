#include "sim/start_packing.hpp"

#include <chrono>
#include <filesystem>

#include "core/log.hpp"
#include "core/number_text.hpp"
#include "sim/fill.hpp"
#include "sim/fill_state.hpp"
#include "sim/grain_source.hpp"
#include "sim/run_settings.hpp"
#include "sim/sample.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {

FillProgress fill_progress(const RunRequest& req, const FillSettings& fill) {
  if (!req.progress) return {};
  const auto t0 = std::chrono::steady_clock::now();
  return [&req, max_time = fill.max_time, threshold = fill.ke_threshold, t0](double t, double ke, std::size_t n,
                                                                            std::uint64_t steps) {
    RunProgress p;
    p.stage = "fill";
    p.time = t;
    p.end_time = max_time;
    p.grains = n;
    p.ke_per_grain = ke;
    p.ke_threshold = threshold;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The fill's own step count: its dt (fill.dt, maybe lowered) is not the discharge's.
    p.steps = steps;
    p.steps_per_second = wall > 0 ? steps / wall : 0;
    req.progress(p);
  };
}

// A fresh sample filled into the hopper and settled, saved to `fill_path`; nullopt when stopped.
std::optional<FillState> fill_hopper(const FillContext& ctx, const std::string& fill_path, const std::string& fkey,
                                     StartPacking& out) {
  const Config& c = ctx.config;
  const SampleSpec spec = sample_spec_from_config(c);
  const Sample sample = draw_sample(spec);
  log_info("sample: " + std::to_string(spec.grains) + " grains, " + spec.distribution + ", seed " +
           std::to_string(spec.seed) + ": realised mean " + fmt(sample.realised_mean) + ", COV " +
           fmt(sample.realised_cov) + " (asked " + fmt(spec.cov) + "), diameters " + fmt(sample.min) + " .. " +
           fmt(sample.max));
  const FillSettings fill = fill_settings_from_config(c);
  SimulationSettings fset = ctx.settings;
  set_world_bounds(fset, Particles{}, ctx.hopper, c.real("hopper.removal_depth"));
  fset.broadphase.world_max.z() = std::max(fset.broadphase.world_max.z(), 20 * ctx.hopper->top());
  FillCheckpoints fck;
  fck.path = ctx.checkpoint_path;
  fck.interval = c.real("output.checkpoint_interval");
  fck.config_key = ctx.config_key;
  fck.stop = ctx.request.stop;
  fck.resume_from = ctx.fill_checkpoint;
  fs::create_directories(fs::absolute(ctx.checkpoint_path).parent_path());
  const double density = c.real("sample.density");
  FillResult fr = run_fill(sample.diameter, *ctx.hopper, density, fset, fill,
                           fill_progress(ctx.request, fill), fck);
  out.fill_steps = fr.steps;
  out.fill_time = fr.time;
  out.fill_wall_seconds = fr.wall_seconds;
  if (fr.interrupted) {
    log_warning("interrupted during the fill at fill time " + fmt(fr.time) + ": checkpoint written to " +
                ctx.checkpoint_path + "; continue with --resume");
    return std::nullopt;
  }
  const std::map<std::string, std::string> info = {
      {"fill.dt_used", fmt(fr.dt)},
      {"fill.time", fmt(fr.time)},
      {"fill.steps", std::to_string(fr.steps)},
      {"fill.ke_per_grain", fmt(fr.ke_per_grain)},
      {"fill.trimmed", std::to_string(fr.trimmed)},
      {"fill.pile_top", fmt(fr.pile_top)},
      {"fill.solid_fraction", fmt(fr.solid_fraction)},
      {"fill.surface", fmt(fr.surface)},
      {"fill.wall_seconds", fmt(fr.wall_seconds)},
      {"fill.sampled_grains", std::to_string(spec.grains)},
      {"fill.sampled_mean", fmt(sample.realised_mean)},
      {"fill.sampled_cov", fmt(sample.realised_cov)},
      {"fill.key", fkey},
  };
  fs::create_directories(fs::absolute(fill_path).parent_path());
  write_fill_state(fill_path, fkey, fr, info, density);
  return read_fill_state(fill_path, fkey, density);
}

}  // namespace

StartPacking prepare_start(const FillContext& ctx) {
  const Config& c = ctx.config;
  const double density = c.real("sample.density");
  StartPacking out;
  const std::string src = c.str("sample.source");
  if (src != "generate") {
    GrainSource source = read_grain_source(src, density);
    out.grains = std::move(source.grains);
    log_info("sample: " + std::to_string(out.grains.size()) + " grains from " + src + " (no fill)");
    out.provenance = std::move(source.info);
    out.provenance["sample.origin"] = src;
  } else {
    const std::string fill_path = fill_state_path(c);
    const std::string fkey = fill_key(c);
    std::optional<FillState> state = read_fill_state(fill_path, fkey, density);
    if (state) {
      out.fill_reused = true;
      log_info("fill: reusing the settled packing " + fill_path + " (fill.key " + fkey + ")");
    } else {
      state = fill_hopper(ctx, fill_path, fkey, out);
      if (!state) {
        out.interrupted = true;
        return out;
      }
    }
    out.grains = std::move(state->grains);
    out.provenance = state->info;
    out.provenance["fill.reused"] = out.fill_reused ? "1" : "0";
    out.provenance["fill.state_file"] = fill_path;
  }
  std::vector<double> d(out.grains.size());
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = 2 * out.grains.radius[k];
  double mean = 0, cov = 0;
  diameter_statistics(d, mean, cov);
  out.provenance["sample.realised_mean"] = fmt(mean);
  out.provenance["sample.realised_cov"] = fmt(cov);
  out.provenance["sample.realised_grains"] = std::to_string(out.grains.size());
  log_info("discharge: " + std::to_string(out.grains.size()) + " grains, realised mean diameter " + fmt(mean) +
           ", COV " + fmt(cov));
  return out;
}

}  // namespace hf
