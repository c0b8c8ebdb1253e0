#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/particles.hpp"
#include "sim/run_checkpoint.hpp"
#include "sim/simulation.hpp"
#include "walls/hopper_walls.hpp"

namespace hf {

// The filling stage: grains placed on an FCC lattice inside the closed hopper and
// the cylinder above its inlet (no overlaps: the lattice's nearest-neighbour
// distance exceeds the largest diameter), dropped under gravity with the plug in,
// with its own time step (fill.dt) and a viscous drag (fill.damping) until the
// kinetic energy per grain is below fill.ke_threshold. Then the free surface is
// made to end at the inlet by removing the grains whose top is above H (the count
// is logged); the grains left are re-numbered 0..N'-1 in their sampling order.
// The lattice's nearest-neighbour distance and its sites' clearance from every wall and the
// plug, as multiples of the largest diameter (spacing > 1: no overlaps).
inline constexpr double kFillLatticeSpacing = 1.02;
inline constexpr double kFillLatticeClearance = 0.51;

struct FillSettings {
  // fill.dt; reduced to half the stability limit when beyond it. 1.4e-4 sits just below half the
  // limit of the lightest grain of a uniform COV 0.4 sample at kn = kt = 1e5 (1.47e-4), and settles
  // the reference in 26 % fewer steps than the former 1e-4 within the fill's tolerance
  // (docs/BENCHMARKS.md "The fill's cost").
  double dt = 1.4e-4;
  double damping = 0.2;        // fill.damping: drag rate (1/time)
  double ke_threshold = 1e-3;  // fill.ke_threshold: per grain
  double max_time = 50;        // fill.max_time
  std::uint64_t check_every = 200;  // steps between kinetic-energy checks
};

// Checkpoints of the fill (stage "fill", see sim/run_checkpoint.hpp): every `interval` of fill
// time, and at the current step when `stop` is set (run_fill then returns interrupted). A fill
// resumed from one ends, bit for bit, where the uninterrupted fill would.
struct FillCheckpoints {
  std::string path;                          // empty: no checkpoints, `stop` ignored
  double interval = 1;                       // fill time between checkpoints (output.checkpoint_interval)
  std::string config_key;                    // stored in them, for the caller to check on resume
  const std::atomic<bool>* stop = nullptr;
  const RunCheckpoint* resume_from = nullptr;  // a stage "fill" checkpoint of this fill to continue
};

struct FillResult {
  bool interrupted = false;    // stopped at a checkpoint: nothing below is final
  Particles grains;            // settled and trimmed, ids 0..N'-1, velocities as settled
  double time = 0;             // simulated filling time
  std::uint64_t steps = 0;
  double dt = 0;               // the time step used
  double ke_per_grain = 0;     // at the end
  std::size_t trimmed = 0;     // grains removed above the inlet
  double pile_top = 0;         // highest grain top before trimming
  double solid_fraction = 0;   // of the settled pile before trimming (sim/pile_measure.hpp)
  double surface = 0;          // its free surface's median level before trimming
  double wall_seconds = 0;      // with the invocations before a resume
};

// Lattice placement of the sample (diameter index = id) inside the hopper, lowest
// sites first. Throws ConfigError naming sample.grains when the grains' solid volume
// exceeds 0.64 of the hopper's volume (they cannot fit below the inlet).
Particles place_in_hopper(const std::vector<double>& diameter, const Hopper& hopper, double density,
                          double& lattice_top);

using FillProgress = std::function<void(double time, double ke_per_grain, std::size_t grains, std::uint64_t steps)>;

FillResult run_fill(const std::vector<double>& diameter, const Hopper& hopper, double density,
                    SimulationSettings settings, const FillSettings& fill, const FillProgress& progress = {},
                    const FillCheckpoints& checkpoints = {});

FillSettings fill_settings_from_config(const Config& config);

}  // namespace hf
