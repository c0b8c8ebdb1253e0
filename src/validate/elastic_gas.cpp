#include "validate/elastic_gas.hpp"

#include <omp.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>

#include "sim/simulation.hpp"
#include "validate/engine_probe.hpp"
#include "walls/plane_wall.hpp"

namespace hf::validate {

namespace {

constexpr double kKn = 1e5;

// n^3 grains of diameter 1 on a cubic lattice of spacing `spacing` starting at
// `origin`, velocities uniform in [-1, 1]^3 plus `drift`, from a fixed seed.
Particles lattice_gas(int n, double spacing, const Vec3& origin, const Vec3& drift, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 v(u(rng), u(rng), u(rng));
        p.add(origin + spacing * Vec3(i + 0.5, j + 0.5, k + 0.5), 1.0, 1.0, drift + v);
      }
  return p;
}

// Kinetic plus the normal springs' energy (frictionless: no tangential springs),
// from the state alone: every overlapping pair (brute force) and wall.
double total_energy(const Particles& g, double box) {
  double e = g.kinetic_energy();
  for (std::size_t a = 0; a < g.size(); ++a) {
    for (std::size_t b = a + 1; b < g.size(); ++b) {
      const double d = g.radius[a] + g.radius[b] - (g.position[a] - g.position[b]).norm();
      if (d > 0) e += 0.5 * kKn * d * d;
    }
    for (int axis = 0; axis < 3; ++axis)
      for (double wall_distance : {g.position[a][axis], box - g.position[a][axis]}) {
        const double d = g.radius[a] - wall_distance;
        if (d > 0) e += 0.5 * kKn * d * d;
      }
  }
  return e;
}

SimulationSettings elastic_settings(double dt) {
  SimulationSettings s;
  s.grain_law = ContactLaw{kKn, kKn, 0.0, 0.0};
  s.wall_law = s.grain_law;
  s.dt = dt;
  s.gravity = Vec3::Zero();
  return s;
}

// 100 steps per grain-grain contact (t_c = pi sqrt(m/2 / kn) = 5.1e-3). Verlet
// is symplectic: there is no secular drift, only the error of the contacts in
// progress, (w dt)^2 / 8 ~ 1.2e-4 of their energy, and what each collision leaves
// behind (the force has a kink at the touch: O((w dt)^2) of that collision's
// energy, random in sign). Both are far below 1e-4 of the total for a few
// hundred grains; the table shows the measured value.
constexpr double kGasDt = 5e-5;


std::vector<ValidationRow> energy_rows(const std::string& name, Effort effort) {
  // 10^3 = 1000 grains at solid fraction 0.1 (box side (1000 pi/6 / 0.1)^(1/3) = 17.4).
  const SingleThread one_thread;
  const int n = 10;
  const double box = std::cbrt(n * n * n * M_PI / 6 / 0.1);
  Simulation sim(lattice_gas(n, box / n, Vec3::Zero(), Vec3::Zero(), 20240611), elastic_settings(kGasDt));
  const Vec3 lo = Vec3::Zero(), hi = Vec3::Constant(box);
  for (int axis = 0; axis < 3; ++axis) {
    sim.add_wall(std::make_unique<PlaneWall>("low" + std::to_string(axis), lo, Vec3::Unit(axis)));
    sim.add_wall(std::make_unique<PlaneWall>("high" + std::to_string(axis), hi, -Vec3::Unit(axis)));
  }
  const double e0 = total_energy(sim.grains(), box);
  // The command runs 1e5 steps; the test 1e4: what the collisions leave behind
  // adds up as a random walk over them, so the 1e-4 bound set for 1e5 steps
  // holds a fortiori for fewer.
  const std::uint64_t steps = effort == Effort::Full ? 100000 : 10000, every = 1000;
  double worst = 0;
  for (std::uint64_t done = 0; done < steps; done += every) {
    sim.advance(every);
    worst = std::max(worst, std::abs(total_energy(sim.grains(), box) - e0));
  }
  const double e1 = total_energy(sim.grains(), box);
  return {make_row(name, "energy_drift(end)", e1, e0, 1e-4),
          make_row(name, "max|E(t)-E0|/E0", worst, 0.0, 1e-4, e0)};
}

std::vector<ValidationRow> momentum_rows(const std::string& name, Effort effort) {
  // 17^3 = 4913 grains packed close (spacing 1.05) so that they collide while
  // the cloud expands; no walls, no gravity. Each pair force enters as +F and
  // -F, so momentum changes by round-off only; with three pair-loop blocks (the
  // last one partial) this also holds for pairs whose j is in a later block.
  const SingleThread one_thread;
  Particles p = lattice_gas(17, 1.05, Vec3::Zero(), Vec3(0.5, -0.2, 0.1), 7);
  double scale = 0;
  for (std::size_t k = 0; k < p.size(); ++k) scale += p.mass[k] * p.velocity[k].norm();
  const Vec3 p0 = p.total_momentum();
  Simulation sim(std::move(p), elastic_settings(kGasDt));
  sim.advance(effort == Effort::Full ? 10000 : 3000);
  const Vec3 p1 = sim.grains().total_momentum();
  return {make_row(name, "|P-P0|/sum(m|v|)", (p1 - p0).norm() / scale, 0.0, 1e-12, 1.0)};
}

// Compares every state array bit for bit.
template <class T>
std::size_t count_differences(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size());
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) n += std::memcmp(&a[k], &b[k], sizeof(T)) != 0;
  return n;
}

Particles run_packing(int threads, bool scalar_law = false) {
  const int previous = omp_get_max_threads();
  omp_set_num_threads(threads);
  set_pair_forces_scalar(scalar_law);
  // 24 x 24 x 8 = 4608 grains of two sizes on a lattice of spacing 1.02, flung at up to 5 per
  // axis in a frictional box under gravity: a dense hot gas with 200-300
  // contacts at any time (springs, sliding, walls), 12 rebuilds with two
  // re-orderings within 3000 steps, and three blocks of the pair loop
  // (PairContacts::kBlockGrains), so that pairs crossing between blocks, and
  // blocks on either thread, are compared too.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  Particles p;
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j)
      for (int k = 0; k < 8; ++k)
        p.add(Vec3(1.02 * i + 0.51, 1.02 * j + 0.51, 1.02 * k + 0.51), (i + j + k) % 2 ? 1.0 : 0.8, 1.0,
              Vec3(u(rng), u(rng), u(rng)));
  SimulationSettings s;
  s.grain_law = ContactLaw{kKn, kKn, 0.2, 0.5};
  s.wall_law = s.grain_law;
  s.dt = 5e-5;
  Simulation sim(std::move(p), s);
  sim.add_wall(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3(0, 0, 1)));
  for (int axis = 0; axis < 2; ++axis) {
    sim.add_wall(std::make_unique<PlaneWall>("low" + std::to_string(axis), Vec3::Zero(), Vec3::Unit(axis)));
    sim.add_wall(std::make_unique<PlaneWall>("high" + std::to_string(axis), Vec3::Constant(24.5), -Vec3::Unit(axis)));
  }
  sim.advance(3000);
  omp_set_num_threads(previous);
  set_pair_forces_scalar(false);
  if (sim.rebuild_count() < 9 || sim.grains().size() <= 2 * PairContacts::kBlockGrains)
    throw std::logic_error("determinism case: too few rebuilds or blocks to compare");
  return sim.grains();
}

double count_state_differences(const Particles& a, const Particles& b) {
  return static_cast<double>(count_differences(a.id, b.id) + count_differences(a.position, b.position) +
                             count_differences(a.velocity, b.velocity) +
                             count_differences(a.angular_velocity, b.angular_velocity));
}

std::vector<ValidationRow> determinism_rows(const std::string& name) {
  return {make_row(name, "values_differing(1 vs 2 threads)", count_state_differences(run_packing(1), run_packing(2)),
                   0.0, 0.0, 1.0)};
}

// The four-lane law against the one-lane law on the same run (pair_forces.hpp).
std::vector<ValidationRow> lanes_rows(const std::string& name) {
  return {make_row(name, "values_differing(4 lanes vs 1)",
                   count_state_differences(run_packing(1, false), run_packing(1, true)), 0.0, 0.0, 1.0)};
}

}  // namespace

std::vector<ValidationCase> elastic_gas_cases() {
  return {{"elastic_gas_box_1000", "elastic_gas", [](Effort e) { return energy_rows("elastic_gas_box_1000", e); }},
          {"momentum_free_gas_4913", "momentum", [](Effort e) { return momentum_rows("momentum_free_gas_4913", e); }}};
}

std::vector<ValidationCase> determinism_cases() {
  std::vector<ValidationCase> cases{{"determinism_threads_1_vs_2", "determinism",
                                     [](Effort) { return determinism_rows("determinism_threads_1_vs_2"); }}};
  // Without AVX2 both runs would take the one-lane law: a comparison that could not fail.
  if (pair_forces_lanes4_available())
    cases.push_back({"determinism_law_lanes4_vs_1", "determinism",
                     [](Effort) { return lanes_rows("determinism_law_lanes4_vs_1"); }});
  return cases;
}

}  // namespace hf::validate
