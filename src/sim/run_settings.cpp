#include "sim/run_settings.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "walls/plane_wall.hpp"

namespace hf {

SimulationSettings settings_from_config(const Config& c) {
  SimulationSettings s;
  s.grain_law = {c.real("contact.kn"), c.real("contact.kt"), c.real("contact.damping_ratio"), c.real("contact.friction")};
  s.wall_law = s.grain_law;
  s.wall_law.friction = c.real("contact.wall_friction");
  s.dt = c.real("time.dt");
  s.gravity = c.vec3("world.gravity");
  s.skin = c.real("broadphase.skin");
  s.broadphase.strategy = c.str("broadphase.strategy");
  s.watchdog.max_overlap_fraction = c.real("watchdog.max_overlap_fraction");
  s.watchdog.overlap_rule = "watchdog.max_overlap_fraction = " + c.str("watchdog.max_overlap_fraction");
  s.watchdog.overlap_check_every = static_cast<std::uint64_t>(c.integer("watchdog.overlap_check_interval"));
  s.watchdog.max_speed_factor = c.real("watchdog.max_speed_factor");
  s.watchdog.factor_rule = "watchdog.max_speed_factor = " + c.str("watchdog.max_speed_factor");
  return s;
}

namespace {
std::vector<double> parse_box(const std::string& v) {
  std::string s = v;
  for (char& ch : s)
    if (ch == ',') ch = ' ';
  std::istringstream in(s);
  std::vector<double> b(6);
  for (auto& x : b) in >> x;
  return b;
}
}  // namespace

void add_world_walls(Simulation& sim, const Config& c, const Hopper* hopper) {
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

double discharge_drop_length(const Config& c, const Hopper* hopper) {
  const std::string walls = c.str("world.walls");
  if (walls == "hopper") {
    const double side = 2 * hopper->inlet_radius();
    return std::sqrt(2 * side * side + std::pow(hopper->top() + c.real("hopper.removal_depth"), 2));
  }
  if (walls == "box") {
    const auto b = parse_box(c.str("world.box"));
    return std::sqrt(std::pow(b[3] - b[0], 2) + std::pow(b[4] - b[1], 2) + std::pow(b[5] - b[2], 2));
  }
  // Free grains fall for the whole run: the drop of time.duration from rest.
  const double t = c.real("time.duration");
  return 0.5 * c.vec3("world.gravity").norm() * t * t;
}

void set_world_bounds(SimulationSettings& s, const Particles& g, const Hopper* hopper, double depth) {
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

}  // namespace hf
