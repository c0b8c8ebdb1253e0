#include "validate/inclined_plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sim/simulation.hpp"
#include "validate/analytic/damped_impact.hpp"
#include "validate/engine_probe.hpp"
#include "walls/plane_wall.hpp"

namespace hf::validate {

namespace {

constexpr double kG = 10, kKn = 1e5, kDiameter = 1;

struct Incline {
  double tan_theta, friction;
  bool lock_rotation = false;
};

struct InclineRun {
  double dt, mass, omega_t;  // omega_t of the sticking spring (rotation included unless locked)
  double max_ratio;          // max over steps of |F_t| / (mu F_n)
  // Centre speed along the slope and R w_y at t1 and t2.
  double t1, t2, u1, u2, spin1, spin2;
};

InclineRun run_incline(const Incline& c, double t1, double t2) {
  const SingleThread one_thread;
  const double theta = std::atan(c.tan_theta);
  const Vec3 g(kG * std::sin(theta), 0, -kG * std::cos(theta));
  Particles p;
  p.add(Vec3::Zero(), kDiameter, 1.0);
  const double m = p.mass[0], r = 0.5 * kDiameter;
  // Start in normal equilibrium, so the normal force is m g cos(theta) from the start.
  p.position[0].z() = r - m * kG * std::cos(theta) / kKn;
  SimulationSettings s;
  s.grain_law = ContactLaw{kKn, kKn, 0.4, c.friction};
  s.wall_law = s.grain_law;
  s.dt = force_zero_impact(m, kKn, 0.4, 1).duration / 200;
  s.gravity = g;
  Simulation sim(std::move(p), s);
  sim.add_wall(std::make_unique<PlaneWall>("slope", Vec3::Zero(), Vec3(0, 0, 1)));
  if (c.lock_rotation) {
    // No rotation-locked grain in the API; an infinite moment of inertia is one.
    sim.mutable_grains().inv_inertia[0] = 0;
    sim.invalidate_pairs();
  }
  InclineRun out{s.dt, m, std::sqrt((c.lock_rotation ? 1.0 : 3.5) * kKn / m), 0, 0, 0, 0, 0, 0, 0};
  const auto n1 = static_cast<std::uint64_t>(std::llround(t1 / s.dt)),
             n2 = static_cast<std::uint64_t>(std::llround(t2 / s.dt));
  for (std::uint64_t n = 1; n <= n2; ++n) {
    sim.step();
    const std::size_t k = slot_of(sim, 0);
    const Vec3 f = sim.grains().force[k] - m * g;  // the wall's force alone
    out.max_ratio = std::max(out.max_ratio, std::hypot(f.x(), f.y()) / (c.friction * f.z()));
    const double u = sim.grains().velocity[k].x(), spin = r * sim.grains().angular_velocity[k].y();
    if (n == n1) out = {out.dt, out.mass, out.omega_t, out.max_ratio, sim.time(), 0, u, 0, spin, 0};
    if (n == n2) {
      out.t2 = sim.time();
      out.u2 = u;
      out.spin2 = spin;
    }
  }
  return out;
}

// Rolling without slip (the spring never reaches the cap). With the spring xi
// unloaded at t = 0 and slip s = u - R w_y: s' = g sin - (7/2)(kt/m) xi, xi' = s,
// so xi = xi_eq (1 - cos wt t), kt xi_eq = (2/7) m g sin, wt = sqrt(7 kt / 2m), and
//   u(t)     = (5/7) g sin t + (2/7) g sin sin(wt t) / wt
//   R w_y(t) = (5/7) g sin (t - sin(wt t) / wt)
//   max |F_t| / (mu F_n) = (4/7) tan / mu.
// The undamped spring overshoots to twice its mean, so an unloaded contact rolls
// without ever slipping only for tan <= (7/4) mu, not the steady (7/2) mu.
std::vector<ValidationRow> rolling_rows(const std::string& name, const Incline& c) {
  const double T = 0.05;
  const InclineRun r = run_incline(c, T, T);
  const double gs = kG * std::sin(std::atan(c.tan_theta)), wt = r.omega_t, t = r.t2;
  const double u_exact = 5.0 / 7.0 * gs * t + 2.0 / 7.0 * gs * std::sin(wt * t) / wt;
  const double spin_exact = 5.0 / 7.0 * gs * (t - std::sin(wt * t) / wt);
  // Verlet's phase error on the spring oscillation, wt t (wt dt)^2 / 24, times
  // its amplitude (2/7) g sin / wt, relative to the mean u ~ (5/7) g sin t:
  // ~ (wt dt)^2 / 60; allowed: (wt dt)^2 / 4 as in the impacts.
  const double tol = 0.25 * (wt * r.dt) * (wt * r.dt);
  // The sampled peak of 1 - cos misses the true one by at most (wt dt)^2 / 8 of it.
  return {make_row(name, "mean_acceleration u(T)/T", r.u2 / t, u_exact / t, tol),
          make_row(name, "R*w(T)/T", r.spin2 / t, spin_exact / t, tol),
          make_row(name, "max|F_t|/(mu*F_n)", r.max_ratio, 4.0 / 7.0 * c.tan_theta / c.friction, tol)};
}

// Gross sliding: after the first spring overshoot reaches the cap, F_t = mu m g cos
// at every step (the slip only grows), so between t1 and t2 velocity Verlet
// integrates constant forces exactly:
//   sphere: a = g (sin - mu cos),  R w_y' = (5/2) mu g cos
//   block (rotation locked): the same a (rotation does not enter the translation
//   while sliding), and w stays 0.
std::vector<ValidationRow> sliding_rows(const std::string& name, const Incline& c) {
  const InclineRun r = run_incline(c, 0.01, 0.05);
  const double th = std::atan(c.tan_theta);
  const double a = kG * (std::sin(th) - c.friction * std::cos(th));
  const double dt = r.t2 - r.t1;
  // Round-off only: sums of ~1e3 increments of ~1e-4 relative to ~1.
  std::vector<ValidationRow> rows{make_row(name, "acceleration", (r.u2 - r.u1) / dt, a, 1e-9),
                                  make_row(name, "max|F_t|/(mu*F_n)", r.max_ratio, 1.0, 1e-12)};
  if (c.lock_rotation)
    rows.push_back(make_row(name, "R*w", r.spin2, 0.0, 0.0, 1.0));
  else
    rows.push_back(make_row(name, "R*angular_acceleration", (r.spin2 - r.spin1) / dt,
                            2.5 * c.friction * kG * std::cos(th), 1e-9));
  return rows;
}

// Just above (7/4) mu the unloaded spring's overshoot reaches the cap: it slips.
std::vector<ValidationRow> threshold_rows(const std::string& name, const Incline& c) {
  const InclineRun r = run_incline(c, 0.02, 0.02);
  return {make_row(name, "max|F_t|/(mu*F_n)", r.max_ratio, std::min(1.0, 4.0 / 7.0 * c.tan_theta / c.friction),
                   0.25 * (r.omega_t * r.dt) * (r.omega_t * r.dt))};
}

}  // namespace

std::vector<ValidationCase> inclined_plane_cases() {
  std::vector<ValidationCase> cases;
  auto add = [&](const char* label, Incline c, auto rows) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "incline_%s_tan=%g_mu=%g", label, c.tan_theta, c.friction);
    const std::string name = buf;
    cases.push_back({name, "inclined", [name, c, rows](Effort) { return rows(name, c); }});
  };
  add("rolls", {0.3, 0.5}, rolling_rows);
  add("rolls_block_would_slide", {0.45, 0.3}, rolling_rows);  // mu < tan < (7/4) mu
  add("rolls_just_below_7/4mu", {0.98 * 1.75 * 0.3, 0.3}, threshold_rows);
  add("slips_just_above_7/4mu", {1.02 * 1.75 * 0.3, 0.3}, threshold_rows);
  add("slides", {0.5, 0.1}, sliding_rows);                          // tan > (7/2) mu
  add("block_slides", {0.45, 0.3, true}, sliding_rows);             // locked rotation, tan > mu
  return cases;
}

}  // namespace hf::validate
