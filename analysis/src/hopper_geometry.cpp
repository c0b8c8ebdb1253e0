#include "hopper_geometry.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/number_text.hpp"
#include "core/printable_text.hpp"

namespace hf::analysis {

double HopperGeometry::wall_radius(double z) const {
  if (angle_deg >= 90) return 0.5 * outlet_diameter;
  return 0.5 * outlet_diameter + z / std::tan(angle_deg * std::numbers::pi / 180);
}

double HopperGeometry::half_plane_area() const {
  const double cot = angle_deg >= 90 ? 0.0 : 1.0 / std::tan(angle_deg * std::numbers::pi / 180);
  return 0.5 * outlet_diameter * height + 0.5 * cot * height * height;
}

namespace {
double number(const std::map<std::string, std::string>& config, const std::string& key, double lo, double hi,
              bool hi_closed) {
  auto it = config.find(key);
  if (it == config.end()) throw std::invalid_argument("/config has no attribute '" + key + "'");
  const double v = whole_number(it->second);
  const bool ok = std::isfinite(v) && v > lo && (hi_closed ? v <= hi : v < hi);
  if (!ok) {
    throw std::invalid_argument("/config " + key + " = '" + printable(it->second) + "': accepted range (" + std::to_string(lo) +
                                ", " + std::to_string(hi) + (hi_closed ? "]" : ")"));
  }
  return v;
}
}  // namespace

HopperGeometry HopperGeometry::from_config(const std::map<std::string, std::string>& config) {
  // The grid and the wall radius come from the analytic cone's keys, which a mesh run ignores:
  // analysing it against them would be silently wrong.
  if (auto m = config.find("hopper.mesh"); m != config.end() && !m->second.empty())
    throw std::invalid_argument("/config hopper.mesh = '" + printable(m->second) +
                                "': the analysis supports the analytic cone only (hopper.mesh empty)");
  HopperGeometry g;
  g.outlet_diameter = number(config, "hopper.outlet_diameter", 0, 1e6, false);
  g.angle_deg = number(config, "hopper.angle", 0, 90, true);
  g.height = number(config, "hopper.height", 0, 1e6, false);
  return g;
}

}  // namespace hf::analysis
