#pragma once
#include <string>

#include "core/config.hpp"
#include "core/particles.hpp"
#include "sim/simulation.hpp"
#include "walls/hopper_walls.hpp"

namespace hf {

// What a run's config says about the engine and its world, shared by the fill and the discharge.
SimulationSettings settings_from_config(const Config& config);
// The walls of world.walls: the hopper (given), the six planes of world.box, or none.
void add_world_walls(Simulation& sim, const Config& config, const Hopper* hopper);
// The watchdog's L (sim/watchdog.hpp) for the discharge of world.walls: the longest fall there is.
double discharge_drop_length(const Config& config, const Hopper* hopper);
// Bounds for strategies that need a world box (sweep-and-prune): the hopper, or the grains, with room.
void set_world_bounds(SimulationSettings& settings, const Particles& grains, const Hopper* hopper, double depth);

}  // namespace hf
