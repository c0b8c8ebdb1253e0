#include "sim/watchdog.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/vec3_text.hpp"

namespace hf {

namespace {

[[noreturn]] void fire(const std::string& reason, const std::string& where, const Particles& grains,
                       const WatchdogLimits& limits, std::uint64_t step, double time) {
  const std::string message = "watchdog: " + reason + "; " + where + ", at step " + std::to_string(step) +
                              " (time " + fmt(time) + ") of the " + limits.stage;
  throw BlowUp(message, reason, grains, step, time, limits.stage);
}

}  // namespace

BlowUp::BlowUp(const std::string& message, std::string reason_, Particles grains_, std::uint64_t step_, double time_,
               std::string stage_)
    : std::runtime_error(message),
      reason(std::move(reason_)),
      grains(std::move(grains_)),
      step(step_),
      time(time_),
      stage(std::move(stage_)) {}

void derive_speed_limit(WatchdogLimits& limits, const Particles& grains, double gravity) {
  if (!std::isfinite(limits.max_speed_factor) || std::isfinite(limits.max_speed)) return;
  double v0 = 0;
  for (const Vec3& v : grains.velocity) v0 = std::max(v0, v.norm());
  const double scale = std::max(std::sqrt(v0 * v0 + 2 * gravity * limits.drop_length), kSlowestFreeFall);
  limits.max_speed = limits.max_speed_factor * scale;
  limits.speed_rule = limits.factor_rule + " times the free-fall scale " + fmt(scale) +
                      " = sqrt(v0^2 + 2 |g| L), never below " + fmt(kSlowestFreeFall) + ", with v0 = " + fmt(v0) +
                      " the fastest grain at the start, |g| = " + fmt(gravity) + ", L = " + fmt(limits.drop_length);
}

void throw_speed_blow_up(const Particles& g, const WatchdogLimits& limits, std::uint64_t step, double time) {
  // Slots move at re-ordering; ids do not: the lowest id is the same grain for any history.
  std::size_t bad = g.size();
  for (std::size_t k = 0; k < g.size(); ++k)
    if (!(g.position[k].allFinite() && g.velocity[k].allFinite()) && (bad == g.size() || g.id[k] < g.id[bad])) bad = k;
  if (bad < g.size())
    fire("grain " + std::to_string(g.id[bad]) + " has a non-finite position or velocity " + fmt(g.velocity[bad]),
         "grain " + std::to_string(g.id[bad]) + " at " + fmt(g.position[bad]), g, limits, step, time);
  std::size_t fastest = 0, farthest = 0;
  for (std::size_t k = 1; k < g.size(); ++k) {
    const double a = g.velocity[k].squaredNorm(), b = g.velocity[fastest].squaredNorm();
    if (a > b || (a == b && g.id[k] < g.id[fastest])) fastest = k;
    const double c = g.position[k].cwiseAbs().maxCoeff(), d = g.position[farthest].cwiseAbs().maxCoeff();
    if (c > d || (c == d && g.id[k] < g.id[farthest])) farthest = k;
  }
  // Flagged with every value finite and no grain too fast: a displacement whose square overflows.
  if (g.velocity[fastest].norm() <= limits.max_speed)
    fire("grain " + std::to_string(g.id[farthest]) + " is so far out that its squared displacement overflows",
         "grain " + std::to_string(g.id[farthest]) + " at " + fmt(g.position[farthest]), g, limits, step, time);
  fire("grain " + std::to_string(g.id[fastest]) + " moves at speed " + fmt(g.velocity[fastest].norm()) +
           ", beyond the limit " + fmt(limits.max_speed) + " (" + limits.speed_rule + ")",
       "grain " + std::to_string(g.id[fastest]) + " at " + fmt(g.position[fastest]) + " with velocity " +
           fmt(g.velocity[fastest]),
       g, limits, step, time);
}

double check_overlaps(const Particles& g, const std::vector<CandidatePair>& pairs,
                      const std::vector<WallContacts>& walls, const std::vector<std::string>& wall_names,
                      const WatchdogLimits& limits, std::uint64_t step, double time) {
  // The worst contact: the largest fraction, first in pair (then wall) order on a tie.
  double worst = 0;
  std::size_t worst_pair = pairs.size(), worst_wall = walls.size(), worst_candidate = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto [i, j] = pairs[p];
    const double overlap = g.radius[i] + g.radius[j] - (g.position[i] - g.position[j]).norm();
    const double fraction = overlap / std::min(g.radius[i], g.radius[j]);
    if (fraction > worst) worst = fraction, worst_pair = p;
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const WallContacts& wc = walls[w];
    for (std::size_t k = 0; k < wc.candidates.grain.size(); ++k) {
      const std::uint32_t grain = wc.candidates.grain[k];
      for (int t = 0; t < wc.count[k]; ++t) {
        const double fraction = wc.touches[k * kMaxWallTouches + t].overlap / g.radius[grain];
        if (fraction > worst) worst = fraction, worst_wall = w, worst_candidate = k, worst_pair = pairs.size();
      }
    }
  }
  if (!(worst > limits.max_overlap_fraction)) return worst;
  if (worst_pair < pairs.size()) {
    const auto [i, j] = pairs[worst_pair];
    const std::uint32_t a = std::min(g.id[i], g.id[j]), b = std::max(g.id[i], g.id[j]);
    const std::size_t sa = g.id[i] == a ? i : j, sb = sa == i ? j : i;
    fire("grains " + std::to_string(a) + " and " + std::to_string(b) + " overlap by " + fmt(worst) +
             " of the smaller radius, beyond " + limits.overlap_rule,
         "grain " + std::to_string(a) + " at " + fmt(g.position[sa]) + " (radius " + fmt(g.radius[sa]) +
             "), grain " + std::to_string(b) + " at " + fmt(g.position[sb]) + " (radius " + fmt(g.radius[sb]) + ")",
         g, limits, step, time);
  }
  const std::uint32_t slot = walls[worst_wall].candidates.grain[worst_candidate];
  fire("grain " + std::to_string(g.id[slot]) + " overlaps the wall '" + wall_names[worst_wall] + "' by " + fmt(worst) +
           " of its radius, beyond " + limits.overlap_rule,
       "grain " + std::to_string(g.id[slot]) + " at " + fmt(g.position[slot]) + " (radius " + fmt(g.radius[slot]) +
           ")",
       g, limits, step, time);
}

}  // namespace hf
