#include "validate/resting_contact.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "sim/simulation.hpp"
#include "validate/analytic/damped_impact.hpp"
#include "validate/engine_probe.hpp"
#include "walls/plane_wall.hpp"

namespace hf::validate {

namespace {

std::vector<ValidationRow> resting_rows(const std::string& name, double diameter) {
  const SingleThread one_thread;
  const double kn = 1e5, gamma = 0.4, g = 10;
  Particles p;
  p.add(Vec3(0, 0, 0.5 * diameter), diameter, 1.0);  // touching, at rest: it sinks to m g / kn
  const double m = p.mass[0];
  SimulationSettings s;
  s.grain_law = ContactLaw{kn, kn, gamma, 0.3};
  s.wall_law = s.grain_law;
  s.dt = force_zero_impact(m, kn, gamma, 1).duration / 200;
  s.gravity = Vec3(0, 0, -g);
  Simulation sim(std::move(p), s);
  sim.add_wall(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3(0, 0, 1)));
  // The overlap oscillates about m g / kn (from 0, never leaving the wall) and
  // decays as exp(-gamma w0 t): 30 / (gamma w0) brings it to 1e-13 of m g / kn.
  const double settle = 30.0 / (gamma * std::sqrt(kn / m));
  sim.advance(static_cast<std::uint64_t>(std::ceil(settle / s.dt)));
  const std::size_t k = slot_of(sim, 0);
  const double overlap = 0.5 * diameter - sim.grains().position[k].z();
  // At rest, Verlet's fixed point is F = 0 exactly: kn delta = m g; left are
  // the decayed transient (1e-13) and round-off of z ~ 0.5 against delta ~ 1e-4
  // (1e-16 / 1e-4 = 1e-12). 1e-6 is the requested bound, far above both.
  return {make_row(name, "overlap", overlap, m * g / kn, 1e-6),
          make_row(name, "speed", sim.grains().velocity[k].norm(), 0.0, 1e-9, std::sqrt(g * diameter))};
}

}  // namespace

std::vector<ValidationCase> resting_contact_cases() {
  std::vector<ValidationCase> cases;
  for (double d : {1.0, 2.0}) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "resting_on_plane_D%g", d);
    const std::string name = buf;
    cases.push_back({name, "resting", [name, d](Effort) { return resting_rows(name, d); }});
  }
  return cases;
}

}  // namespace hf::validate
