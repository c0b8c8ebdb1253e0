#include "validate/oblique_impact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sim/simulation.hpp"
#include "validate/analytic/damped_impact.hpp"
#include "validate/analytic/dashpot_lag.hpp"
#include "validate/analytic/oblique_impact.hpp"
#include "validate/engine_probe.hpp"
#include "walls/plane_wall.hpp"

namespace hf::validate {

namespace {

constexpr double kDiameter = 1.0, kNormalSpeed = 1.0;
const double kMass = M_PI / 6.0;

ObliqueImpactInput input_of(const ObliqueImpactSpec& s) {
  return {kMass, 0.5 * kDiameter, s.kn, s.kn * s.kt_over_kn, s.damping_ratio, s.friction, kNormalSpeed,
          kNormalSpeed * s.tangential_over_normal};
}

}  // namespace

ObliqueImpactMeasurement run_oblique_impact(const ObliqueImpactSpec& s) {
  const SingleThread one_thread;
  const ObliqueImpactInput in = input_of(s);
  const ImpactPrediction normal = force_zero_impact(kMass, s.kn, s.damping_ratio, kNormalSpeed);
  const double dt = normal.duration / s.steps_per_contact;
  const double gap = kNormalSpeed * 10.5 * dt;  // touch midway between force evaluations (normal_impact.cpp)

  Particles p;
  p.add(Vec3(0, 0, 0.5 * kDiameter + gap), kDiameter, 1.0, Vec3(in.vt, 0, -in.vn));
  SimulationSettings settings;
  settings.grain_law = ContactLaw{s.kn, in.kt, s.damping_ratio, s.friction};
  settings.wall_law = settings.grain_law;
  settings.dt = dt;
  settings.gravity = Vec3::Zero();
  Simulation sim(std::move(p), settings);
  sim.add_wall(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3(0, 0, 1)));

  double excess = 0, max_fn = 0;
  bool touched = false;
  for (long n = 0; n < 20L + 4L * s.steps_per_contact; ++n) {
    sim.step();
    const std::size_t k = slot_of(sim, 0);
    const Vec3 f = sim.grains().force[k];  // gravity is 0: all of it is the wall's
    const double fn = f.z(), ft = std::hypot(f.x(), f.y());
    excess = std::max(excess, ft - s.friction * fn);
    max_fn = std::max(max_fn, fn);
    if (fn > 0) touched = true;
    if (touched && sim.grains().position[k].z() > 0.5 * kDiameter) break;
  }
  const std::size_t k = slot_of(sim, 0);
  const Vec3 v = sim.grains().velocity[k], w = sim.grains().angular_velocity[k];
  const double jn = kMass * (v.z() + in.vn), jt = kMass * (v.x() - in.vt);
  return {v.z() / in.vn, v.x() / in.vt, 0.5 * kDiameter * w.y() / in.vt, std::abs(jt) / (s.friction * jn),
          excess / (s.friction * max_fn), dt};
}

std::vector<ValidationRow> oblique_impact_rows(const std::string& name, const ObliqueImpactSpec& s) {
  const ObliqueImpactInput in = input_of(s);
  const ObliqueImpactMeasurement m = run_oblique_impact(s);
  const ImpactPrediction normal = force_zero_impact(kMass, s.kn, s.damping_ratio, kNormalSpeed);
  const ImpactPrediction lag = dashpot_lag_prediction(kMass, s.kn, s.damping_ratio, kNormalSpeed, m.dt);
  const bool sticking_limit = s.friction >= 1e3;
  const ObliqueImpactOutcome ref = sticking_limit ? sticking_impact(in, normal.restitution, normal.duration)
                                                  : integrate_oblique_impact(in, 20000);
  const double w0dt = std::sqrt(s.kn / kMass) * m.dt, wtdt = std::sqrt(3.5 * in.kt / kMass) * m.dt;
  // Tangential impulse error per unit mass, first order in dt, from three sources:
  //  - the normal impulse is off by the dashpot lag, and J_t follows it in the ratio
  //    |J_t| / J_n of the reference (mu when sliding throughout, less otherwise);
  //  - the lag shortens the contact, and a sticking spring's impulse (2/7) vt (1 - cos wt t)
  //    moves by at most (2/7) vt wt dt*;
  //  - the spring force left at the end is cut at a step boundary: half a step of it.
  // Plus velocity Verlet's (wt dt)^2 / 4 (dashpot_lag.hpp). In units of vt.
  const double wt = std::sqrt(3.5 * in.kt / kMass);
  const double jt_over_jn = std::abs(1 - ref.tangential_ratio) * in.vt / ((1 + ref.normal_restitution) * in.vn);
  const double dj = jt_over_jn * in.vn * std::abs(lag.restitution - normal.restitution) +
                    (2.0 / 7.0) * in.vt * wt * std::abs(lag.duration - normal.duration) +
                    ref.end_spring_force * m.dt / (2 * kMass);
  const double second = 0.25 * std::max(w0dt, wtdt) * std::max(w0dt, wtdt);
  std::vector<ValidationRow> rows{
      make_row(name, "normal_restitution", m.normal_restitution, ref.normal_restitution,
               verlet_impact_tolerance(normal.restitution, lag.restitution, w0dt)),
      make_row(name, "vt_out/vt_in", m.tangential_ratio, ref.tangential_ratio, dj / in.vt + second, 1.0),
      make_row(name, "R*w_out/vt_in", m.spin_ratio, ref.spin_ratio, 2.5 * dj / in.vt + second, 1.0),
      // The cap is applied in the law itself: exceeding it is round-off only.
      make_row(name, "coulomb_excess", m.coulomb_excess, 0.0, 1e-12, 1.0)};
  if (slides_throughout(in, normal.restitution)) {
    const ObliqueImpactOutcome slide = sliding_impact(in, normal.restitution);
    // Sliding from the first force evaluation to the last: J_t = mu J_n step by step.
    rows.push_back(make_row(name, "|J_t|/(mu*J_n)", m.impulse_ratio, 1.0, 1e-12));
    rows.push_back(make_row(name, "vt_out/vt_in(sliding)", m.tangential_ratio, slide.tangential_ratio, second, 1.0));
    rows.push_back(make_row(name, "R*w_out/vt_in(sliding)", m.spin_ratio, slide.spin_ratio, second, 1.0));
  }
  return rows;
}

std::vector<ValidationCase> oblique_impact_cases() {
  struct Family {
    const char* label;
    double kt_over_kn, damping_ratio, friction;
    std::vector<double> ratios;
  };
  const std::vector<Family> families = {
      {"kt1_g0.2", 1.0, 0.2, 0.3, {0.2, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0}},
      {"kt1_g0.0", 1.0, 0.0, 0.3, {0.5, 1.0, 2.5, 5.0, 10.0}},
      {"kt2/7_g0.2", 2.0 / 7.0, 0.2, 0.3, {0.5, 2.0, 5.0}},
      {"kt1_g0.2_sticking_limit", 1.0, 0.2, 1e6, {1.0}},
      {"kt2/7_g0.2_sticking_limit", 2.0 / 7.0, 0.2, 1e6, {1.0}},
  };
  std::vector<ValidationCase> cases;
  for (const auto& f : families)
    for (double r : f.ratios) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "oblique_%s_vt/vn=%g", f.label, r);
      const std::string name = buf;
      ObliqueImpactSpec s;
      s.kt_over_kn = f.kt_over_kn;
      s.damping_ratio = f.damping_ratio;
      s.friction = f.friction;
      s.tangential_over_normal = r;
      cases.push_back({name, "oblique", [name, s](Effort) { return oblique_impact_rows(name, s); }});
    }
  return cases;
}

}  // namespace hf::validate
