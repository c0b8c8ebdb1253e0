#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/log.hpp"
#include "sim/space_filling_order.hpp"

namespace hf {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Sorted (key, shear) lookup used to hand springs from one pair list to the next.
Vec3 find_shear(const std::vector<std::uint64_t>& keys, const std::vector<Vec3>& shear, std::uint64_t key) {
  const auto it = std::lower_bound(keys.begin(), keys.end(), key);
  return (it != keys.end() && *it == key) ? shear[it - keys.begin()] : Vec3::Zero();
}

void sort_history(std::vector<std::uint64_t>& keys, std::vector<Vec3>& values) {
  std::vector<std::size_t> order(keys.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  std::vector<std::uint64_t> k2(keys.size());
  std::vector<Vec3> v2(values.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    k2[k] = keys[order[k]];
    v2[k] = values[order[k]];
  }
  keys.swap(k2);
  values.swap(v2);
}

}  // namespace

double Simulation::stable_time_step(const Particles& g, const ContactLaw& grain, const ContactLaw& wall) {
  if (g.empty()) return std::numeric_limits<double>::infinity();
  const double m_min = *std::min_element(g.mass.begin(), g.mass.end());
  // Velocity Verlet is stable for omega dt < 2 on an undamped oscillator and
  // for omega dt < 2 (sqrt(1 + z^2) - z) with damping ratio z. The tangential
  // spring of a solid sphere (rotation included) has omega_t^2 = 7/2 k_t / m_eff.
  auto limit = [](const ContactLaw& law, double m_eff) {
    const double z = law.damping_ratio;
    const double dt_n = 2.0 / std::sqrt(law.kn / m_eff) * (std::sqrt(1 + z * z) - z);
    const double dt_t = 2.0 / std::sqrt(3.5 * law.kt / m_eff);
    return std::min(dt_n, dt_t);
  };
  return std::min(limit(grain, 0.5 * m_min), limit(wall, m_min));
}

double Simulation::shortest_contact_duration(const Particles& g, const ContactLaw& law) {
  if (g.empty()) return std::numeric_limits<double>::infinity();
  const double m_eff = 0.5 * *std::min_element(g.mass.begin(), g.mass.end());
  const double z = law.damping_ratio;
  return M_PI / (std::sqrt(law.kn / m_eff) * std::sqrt(1 - z * z));
}

Simulation::Simulation(Particles grains, SimulationSettings settings)
    : grains_(std::move(grains)), settings_(std::move(settings)), neighbors_(settings_.broadphase, settings_.skin) {
  if (!(settings_.dt > 0)) throw std::invalid_argument("time step must be > 0");
  const double limit = stable_time_step(grains_, settings_.grain_law, settings_.wall_law);
  if (settings_.dt > limit) {
    std::ostringstream os;
    os << "time step " << settings_.dt << " is beyond the stability limit " << limit
       << " of the stiffest contact of the lightest grain (tangential mode sqrt(7 kt / 2 m_eff))";
    throw std::invalid_argument(os.str());
  }
  const double steps_per_contact = shortest_contact_duration(grains_, settings_.grain_law) / settings_.dt;
  if (steps_per_contact < 20) {
    std::ostringstream os;
    os << "time step " << settings_.dt << " resolves the lightest grains' contact with only " << steps_per_contact
       << " steps (fewer than 20): expect errors in restitution";
    log_warning(os.str());
  }
  derive_speed_limit(settings_.watchdog, grains_, settings_.gravity.norm());
}

Simulation::~Simulation() = default;

void Simulation::add_wall(std::unique_ptr<Wall> wall) {
  walls_.push_back(std::move(wall));
  wall_contacts_.emplace_back();
  invalidate_pairs();
}

void Simulation::remove_wall(const std::string& name) {
  for (std::size_t w = 0; w < walls_.size(); ++w)
    if (walls_[w]->name() == name) {
      walls_.erase(walls_.begin() + w);
      wall_contacts_.erase(wall_contacts_.begin() + w);
      invalidate_pairs();
      return;
    }
  throw std::invalid_argument("no wall named '" + name + "'");
}

TangentialHistory Simulation::export_history() const {
  TangentialHistory h;
  for (std::size_t p = 0; p < pairs_.size(); ++p)
    if (pairs_.shear[p].squaredNorm() > 0) {  // springs of pairs apart are zero
      h.pair_keys.push_back(pair_key(grains_.id[pairs_.pair[p].i], grains_.id[pairs_.pair[p].j]));
      h.pair_shear.push_back(pairs_.shear[p]);
    }
  for (std::size_t w = 0; w < wall_contacts_.size(); ++w) {
    const auto& wc = wall_contacts_[w];
    for (std::size_t k = 0; k < wc.candidates.grain.size(); ++k)
      // Every slot, not just the touches counted at the last force evaluation:
      // right after a rebuild the counts are reset but the carried springs are live.
      for (int t = 0; t < kMaxWallTouches; ++t) {
        const auto& s = wc.shear[k * kMaxWallTouches + t];
        if (s.squaredNorm() > 0) {
          h.wall_keys.push_back(wall_key(w, t, grains_.id[wc.candidates.grain[k]]));
          h.wall_shear.push_back(s);
        }
      }
  }
  sort_history(h.pair_keys, h.pair_shear);
  sort_history(h.wall_keys, h.wall_shear);
  return h;
}

void Simulation::set_pair_springs(const TangentialHistory& h) {
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    pairs_.shear[p] = find_shear(h.pair_keys, h.pair_shear,
                                 pair_key(grains_.id[pairs_.pair[p].i], grains_.id[pairs_.pair[p].j]));
    pairs_.spring_live[p] = pairs_.shear[p].squaredNorm() > 0;
  }
}

// Right after build_pairs (every spring zero).
void Simulation::import_history(const TangentialHistory& h) {
  set_pair_springs(h);
  for (std::size_t w = 0; w < wall_contacts_.size(); ++w) {
    auto& wc = wall_contacts_[w];
    if (h.wall_keys.empty()) continue;
    for (std::size_t k = 0; k < wc.candidates.grain.size(); ++k)
      for (int t = 0; t < kMaxWallTouches; ++t)
        wc.shear[k * kMaxWallTouches + t] =
            find_shear(h.wall_keys, h.wall_shear, wall_key(w, t, grains_.id[wc.candidates.grain[k]]));
  }
}

void Simulation::restore(const RestoredState& s) {
  if (s.pair_reference.size() != grains_.size())
    throw std::invalid_argument("restore: " + std::to_string(s.pair_reference.size()) +
                                " pair-list reference positions for " + std::to_string(grains_.size()) + " grains");
  time_ = s.time;
  step_count_ = s.step_count;
  removed_ids_ = s.removed_ids;
  removed_mass_ = s.removed_mass;
  stats_.rebuilds = s.rebuilds_at_checkpoint;
  // The slots are those of the last rebuild (nothing moves them in between), so
  // the grains at the reference positions are what that rebuild saw after its
  // removal and re-ordering: the same pairs, dashpots and wall candidates.
  Particles at_rebuild = grains_;
  at_rebuild.position = s.pair_reference;
  build_pairs(at_rebuild);
  import_history(s.history);
}

void Simulation::remove_fallen() {
  if (!(settings_.removal_z > -std::numeric_limits<double>::infinity())) return;
  std::vector<char> keep(grains_.size(), 1);
  bool any = false;
  for (std::size_t k = 0; k < grains_.size(); ++k)
    if (grains_.position[k].z() < settings_.removal_z) {
      keep[k] = 0;
      any = true;
      removed_ids_.push_back(grains_.id[k]);
      removed_mass_ += grains_.mass[k];
    }
  if (any) grains_.compact(keep);
}

void Simulation::rebuild_pairs() {
  const auto t0 = std::chrono::steady_clock::now();
  TangentialHistory carried = export_history();

  remove_fallen();
  if (settings_.reorder_every > 0 && stats_.rebuilds % settings_.reorder_every == 0)
    grains_.permute(morton_order(grains_.position, 1.0));
  build_pairs(grains_);
  import_history(carried);
  ++stats_.rebuilds;
  stats_.broadphase_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Simulation::build_pairs(const Particles& at) {
  std::vector<CandidatePair> pairs;
  neighbors_.rebuild(at, pairs);
  pairs_.reset(std::move(pairs), grains_.size());
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto [i, j] = pairs_.pair[p];
    pairs_.dashpot[p] = settings_.grain_law.dashpot(1.0 / (grains_.inv_mass[i] + grains_.inv_mass[j]));
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    auto& wc = wall_contacts_[w];
    walls_[w]->find_candidates(at.position, at.radius, 0.5 * neighbors_.skin(), wc.candidates);
    wc.reset_sizes(pairs_.blocks());
  }
  coordination_.assign(grains_.size(), 0);
  force_sums_.resize(grains_.size());
  position_radius_.resize(grains_.size());
  for (std::size_t g = 0; g < grains_.size(); ++g) position_radius_[g] = {grains_.position[g], grains_.radius[g]};
  pairs_valid_ = true;
  stats_.pairs = pairs_.size();
  stats_.crossing_pairs = pairs_.crossing_sums.size();
  stats_.wall_candidates = 0;
  for (const auto& wc : wall_contacts_) stats_.wall_candidates += wc.candidates.grain.size();
}

void Simulation::compute_forces(double half_kick) {
  const double dt = settings_.dt;
  const ContactLaw law = settings_.grain_law;
  const ContactLaw wlaw = settings_.wall_law;
  const Vec3 gravity = settings_.gravity;
  const double drag = settings_.drag;
  const std::size_t n = grains_.size();
  Vec3* v = grains_.velocity.data();
  Vec3* w = grains_.angular_velocity.data();
  const double* r = grains_.radius.data();
  const double* mass = grains_.mass.data();
  const double* inv_m = grains_.inv_mass.data();
  const double* inv_i = grains_.inv_inertia.data();
  Vec3* force = grains_.force.data();
  Vec3* torque = grains_.torque.data();
  std::uint16_t* coordination = coordination_.data();
  ForceSums* sums = force_sums_.data();
  const PairForceArrays pair_arrays{pairs_.pair.data(),
                                    position_radius_.data(),
                                    v,
                                    w,
                                    pairs_.dashpot.data(),
                                    pairs_.shear.data(),
                                    pairs_.spring_live.data(),
                                    sums,
                                    pairs_.crossing_slot.data(),
                                    pairs_.crossing_sums.data(),
                                    static_cast<double>(++force_evaluations_),
                                    pairs_.touching_list.data()};
  const ForceSums* crossing_sums = pairs_.crossing_sums.data();

  // Each block, on one thread: body forces, its pairs in pair order, then its
  // grains' wall contacts (see PairContacts).
  const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(pairs_.blocks());
  std::size_t touching = 0, wall_touching = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : touching, wall_touching)
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    const std::size_t g_begin = static_cast<std::size_t>(b) * PairContacts::kBlockGrains;
    const std::size_t g_end = std::min(n, g_begin + PairContacts::kBlockGrains);
    for (std::size_t g = g_begin; g < g_end; ++g) {
      const Vec3 body = mass[g] * (gravity - drag * v[g]);
      sums[g] = {{body.x(), body.y(), body.z(), 0.0}, {0.0, 0.0, 0.0, 0.0}};
    }
    touching += add_block_pair_forces(law, dt, pair_arrays, pairs_.block_first_pair[b], pairs_.block_first_pair[b + 1]);

    for (std::size_t wi = 0; wi < walls_.size(); ++wi) {
      auto& wc = wall_contacts_[wi];
      const std::size_t k_begin = wc.block_first[b], k_end = wc.block_first[b + 1];
      walls_[wi]->find_touches_between(k_begin, k_end, grains_.position, grains_.radius, wc.candidates, wc.touches,
                                       wc.count);
      for (std::size_t k = k_begin; k < k_end; ++k) {
        const std::uint32_t g = wc.candidates.grain[k];
        // Springs of touches that ended are released.
        for (int t = wc.count[k]; t < kMaxWallTouches; ++t) wc.shear[k * kMaxWallTouches + t].setZero();
        for (int t = 0; t < wc.count[k]; ++t) {
          const WallTouch& touch = wc.touches[k * kMaxWallTouches + t];
          const ContactKinematics c{touch.normal, touch.overlap,
                                    contact_relative_velocity(v[g], w[g], r[g], Vec3::Zero(), Vec3::Zero(), 0.0,
                                                              touch.normal),
                                    mass[g]};
          const ContactForce f = evaluate_contact(wlaw, c, dt, wc.shear[k * kMaxWallTouches + t]);
          const Vec3 wall_torque = r[g] * touch.normal.cross(f.tangential);
          for (int axis = 0; axis < 3; ++axis) {
            sums[g].f[axis] += f.force[axis];
            sums[g].t[axis] -= wall_torque[axis];
          }
          ++wall_touching;
        }
      }
    }
  }
  stats_.touching = touching;
  stats_.wall_touching = wall_touching;

  // Crossing pairs reach their j in a fixed order; then the closing half-kick.
#pragma omp parallel for schedule(static)
  for (std::size_t g = 0; g < n; ++g) {
    ForceSums s = sums[g];
    const std::uint32_t e_end = pairs_.crossing_j_offset[g + 1];
    for (std::uint32_t e = pairs_.crossing_j_offset[g]; e < e_end; ++e)
      add_crossing_slot(s, crossing_sums[e], pair_arrays.stamp, r[g]);
    force[g] = Vec3(s.f[0], s.f[1], s.f[2]);
    torque[g] = Vec3(s.t[0], s.t[1], s.t[2]);
    coordination[g] = touching_count(s);
    if (half_kick != 0.0) {
      v[g] += half_kick * inv_m[g] * force[g];
      w[g] += half_kick * inv_i[g] * torque[g];
    }
  }
}

void Simulation::step() {
  if (!pairs_valid_) {
    rebuild_pairs();
    compute_forces(0.0);
  }
  const double half = 0.5 * settings_.dt;
  const double dt = settings_.dt;
  const std::size_t n = grains_.size();
  Vec3* x = grains_.position.data();
  Vec3* v = grains_.velocity.data();
  Vec3* w = grains_.angular_velocity.data();
  const Vec3* f = grains_.force.data();
  const Vec3* t = grains_.torque.data();
  const double* inv_m = grains_.inv_mass.data();
  const double* inv_i = grains_.inv_inertia.data();
  const Vec3* ref = neighbors_.reference().data();
  PositionRadius* xr = position_radius_.data();

  // The first kick is fused with the drift, the displacement check and the watchdog's speed
  // check: one pass over the grains. The watchdog only reads; it changes no value.
  double max_disp2 = 0;
  const double max_speed2 = settings_.watchdog.max_speed * settings_.watchdog.max_speed;
  int flagged = 0;
#pragma omp parallel for schedule(static) reduction(max : max_disp2) reduction(| : flagged)
  for (std::size_t g = 0; g < n; ++g) {
    v[g] += half * inv_m[g] * f[g];
    w[g] += half * inv_i[g] * t[g];
    x[g] += dt * v[g];
    xr[g].x = x[g];
    const double disp2 = (x[g] - ref[g]).squaredNorm();
    max_disp2 = std::max(max_disp2, disp2);
    // A NaN fails both comparisons, and an infinite position gives an infinite displacement
    // (std::max above would let a NaN displacement through unnoticed).
    flagged |= static_cast<int>(!(v[g].squaredNorm() <= max_speed2)) | static_cast<int>(!(disp2 < kInfinity));
  }
  if (flagged) throw_speed_blow_up(grains_, settings_.watchdog, step_count_ + 1, time_ + dt);
  const double half_skin = 0.5 * neighbors_.skin();
  if (max_disp2 > half_skin * half_skin) rebuild_pairs();

  // Forces at the new positions, then the closing half-kick (fused).
  compute_forces(half);
  time_ += dt;
  ++step_count_;
  // Overlaps need a distance per pair: a pass of their own, so only every few steps (an overlap
  // that matters grows over many steps: a contact lasts hundreds).
  const std::uint64_t every = settings_.watchdog.overlap_check_every;
  if (every != 0 && step_count_ % every == 0) {
    std::vector<std::string> wall_names;
    for (const auto& wall : walls_) wall_names.push_back(wall->name());
    const double worst =
        check_overlaps(grains_, pairs_.pair, wall_contacts_, wall_names, settings_.watchdog, step_count_, time_);
    stats_.largest_overlap_fraction = std::max(stats_.largest_overlap_fraction, worst);
  }
}

void Simulation::advance(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) step();
}

}  // namespace hf
