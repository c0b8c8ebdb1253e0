#include "bench/box_walls.hpp"

#include <memory>

#include "walls/plane_wall.hpp"

namespace hf::bench {

void add_box_walls(Simulation& sim, const Vec3& lo, const Vec3& hi, bool with_floor) {
  if (with_floor) sim.add_wall(std::make_unique<PlaneWall>("floor", lo, Vec3(0, 0, 1)));
  sim.add_wall(std::make_unique<PlaneWall>("x-", lo, Vec3(1, 0, 0)));
  sim.add_wall(std::make_unique<PlaneWall>("x+", hi, Vec3(-1, 0, 0)));
  sim.add_wall(std::make_unique<PlaneWall>("y-", lo, Vec3(0, 1, 0)));
  sim.add_wall(std::make_unique<PlaneWall>("y+", hi, Vec3(0, -1, 0)));
}

}  // namespace hf::bench
