#include "validate/normal_impact.hpp"

#include <cmath>
#include <memory>

#include "core/particles.hpp"
#include "sim/simulation.hpp"
#include "validate/analytic/damped_impact.hpp"
#include "validate/analytic/dashpot_lag.hpp"
#include "validate/engine_probe.hpp"
#include "walls/plane_wall.hpp"

namespace hf::validate {

namespace {

double sphere_mass(double d) { return M_PI * d * d * d / 6.0; }

double reduced_mass(const NormalImpactSpec& s) {
  const double m1 = sphere_mass(s.first_diameter);
  if (s.second_diameter == 0) return m1;
  const double m2 = sphere_mass(s.second_diameter);
  return m1 * m2 / (m1 + m2);
}

// Overlap and its rate (positive while approaching), from the engine's state.
struct NormalState {
  double overlap, rate;
};

NormalState normal_state(const Simulation& sim, bool wall) {
  const auto& g = sim.grains();
  const std::size_t a = slot_of(sim, 0);
  if (wall) return {g.radius[a] - g.position[a].z(), -g.velocity[a].z()};
  const std::size_t b = slot_of(sim, 1);
  const Vec3 d = g.position[b] - g.position[a];
  const double dist = d.norm();
  return {g.radius[a] + g.radius[b] - dist, (g.velocity[a] - g.velocity[b]).dot(d / dist)};
}

}  // namespace

NormalImpactMeasurement run_normal_impact(const NormalImpactSpec& s) {
  const SingleThread one_thread;
  const bool wall = s.second_diameter == 0;
  const double m_eff = reduced_mass(s);
  const ImpactPrediction exact = force_zero_impact(m_eff, s.kn, s.damping_ratio, s.approach_speed);
  const double dt = exact.duration / s.steps_per_contact;
  // The first touch falls midway between two force evaluations: Verlet applies
  // the force found at x(t_n) over [t_n - dt/2, t_n + dt/2], so the dashpot's
  // jump to c v0 at the touch then starts on time; any other phase adds a
  // first-order error of up to +-gamma w0 dt / 2 in e (a set-up artefact).
  const double gap = s.approach_speed * 10.5 * dt;

  Particles p;
  if (wall) {
    p.add(Vec3(0, 0, 0.5 * s.first_diameter + gap), s.first_diameter, 1.0, Vec3(0, 0, -s.approach_speed));
  } else {
    // A centre-of-mass drift off the line of centres, so momentum is not trivially 0.
    const double m1 = sphere_mass(s.first_diameter), m2 = sphere_mass(s.second_diameter);
    const Vec3 drift(0.3, 0.2, -0.1);
    p.add(Vec3(-0.5 * s.first_diameter - 0.5 * gap, 0, 0), s.first_diameter, 1.0,
          drift + Vec3(s.approach_speed * m2 / (m1 + m2), 0, 0));
    p.add(Vec3(0.5 * s.second_diameter + 0.5 * gap, 0, 0), s.second_diameter, 1.0,
          drift - Vec3(s.approach_speed * m1 / (m1 + m2), 0, 0));
  }
  double momentum_scale = 0;
  for (std::size_t k = 0; k < p.size(); ++k) momentum_scale += p.mass[k] * p.velocity[k].norm();
  const Vec3 p_start = p.total_momentum();

  SimulationSettings settings;
  settings.grain_law = ContactLaw{s.kn, s.kn, s.damping_ratio, 0.0};
  settings.wall_law = settings.grain_law;
  settings.dt = dt;
  settings.gravity = Vec3::Zero();
  Simulation sim(std::move(p), settings);
  if (wall) sim.add_wall(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3(0, 0, 1)));

  const double c = settings.grain_law.dashpot(m_eff);
  NormalState prev = normal_state(sim, wall);
  double prev_force = 0, t_on = -1, t_end = -1;
  double peak[3] = {-1, -1, -1};  // samples before, at and after the largest overlap
  bool peak_open = false;
  const long max_steps = 20L + 4L * s.steps_per_contact;
  for (long n = 0; n < max_steps; ++n) {
    sim.step();
    const NormalState now = normal_state(sim, wall);
    const double force = s.kn * now.overlap + c * now.rate;  // unclamped: its zero ends the contact
    if (t_on < 0 && prev.overlap < 0 && now.overlap >= 0)
      t_on = sim.time() - dt * now.overlap / (now.overlap - prev.overlap);  // uniform motion before
    if (t_on >= 0 && t_end < 0 && prev_force > 0 && force <= 0)
      t_end = sim.time() - dt * force / (force - prev_force);
    if (peak_open) {
      peak[2] = now.overlap;
      peak_open = false;
    }
    if (now.overlap > peak[1]) {
      peak[0] = prev.overlap;
      peak[1] = now.overlap;
      peak_open = true;
    }
    prev = now;
    prev_force = t_on >= 0 ? force : 0;
    if (t_end >= 0 && now.overlap < 0) break;
  }
  const NormalState after = normal_state(sim, wall);
  const Vec3 p_end = sim.grains().total_momentum();
  return {-after.rate / s.approach_speed,
          t_end - t_on,
          parabolic_peak(peak[0], peak[1], peak[2]),
          wall ? 0.0 : (p_end - p_start).norm() / momentum_scale,
          m_eff,
          dt};
}

std::vector<ValidationRow> normal_impact_rows(const std::string& name, const NormalImpactSpec& s) {
  const NormalImpactMeasurement m = run_normal_impact(s);
  const ImpactPrediction exact = force_zero_impact(m.m_eff, s.kn, s.damping_ratio, s.approach_speed);
  const ImpactPrediction lag = dashpot_lag_prediction(m.m_eff, s.kn, s.damping_ratio, s.approach_speed, m.dt);
  const double w0dt = std::sqrt(s.kn / m.m_eff) * m.dt;
  std::vector<ValidationRow> rows{
      make_row(name, "restitution", m.restitution, exact.restitution,
               verlet_impact_tolerance(exact.restitution, lag.restitution, w0dt)),
      make_row(name, "contact_duration", m.duration, exact.duration,
               verlet_impact_tolerance(exact.duration, lag.duration, w0dt)),
      make_row(name, "max_overlap", m.max_overlap, exact.max_overlap,
               verlet_impact_tolerance(exact.max_overlap, lag.max_overlap, w0dt))};
  // Forces of a pair are applied as +F and -F: momentum changes by round-off
  // only, a few ulp of the momenta per step over ~ 10 + 200 steps.
  if (s.second_diameter != 0) rows.push_back(make_row(name, "momentum_drift", m.momentum_drift, 0.0, 1e-13, 1.0));
  return rows;
}

}  // namespace hf::validate
