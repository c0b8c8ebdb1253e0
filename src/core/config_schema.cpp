// The schema of every config key: one table, one line per key. Append new keys here;
// DESIGN.md lists the names others rely on. Units: mean grain diameter D = 1, grain
// density 1, gravity 10.
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/config.hpp"
#include "core/config_checks.hpp"

namespace hf {
namespace {
using Kind = ConfigKey::Kind;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kInt63 = 9223372036854775807.0;  // 2^63-1 (rounds to 2^63 as a double)

enum Bounds { Closed, MinOpen, MaxOpen, BothOpen };

ConfigKey make(const char* name, Kind kind, const char* def, const char* help) {
  ConfigKey k;
  k.name = name;
  k.kind = kind;
  k.default_value = def;
  k.help = help;
  return k;
}
ConfigKey real_key(const char* name, const char* def, double lo, double hi, Bounds b, const char* help) {
  ConfigKey k = make(name, Kind::Real, def, help);
  k.min = lo;
  k.max = hi;
  k.min_open = (b == MinOpen || b == BothOpen);
  k.max_open = (b == MaxOpen || b == BothOpen);
  return k;
}
ConfigKey int_key(const char* name, const char* def, double lo, double hi, const char* help) {
  ConfigKey k = make(name, Kind::Integer, def, help);
  k.min = lo;
  k.max = hi;
  return k;
}
ConfigKey choice_key(const char* name, const char* def, std::vector<std::string> choices, const char* help) {
  ConfigKey k = make(name, Kind::Choice, def, help);
  k.choices = std::move(choices);
  return k;
}

// world.box: "xmin ymin zmin xmax ymax zmax", spaces or commas, each min < max.
std::string check_box(const std::string& v) {
  std::string s = v;
  for (char& c : s)
    if (c == ',') c = ' ';
  std::istringstream in(s);
  double x[6];
  int n = 0;
  std::string tok;
  while (in >> tok) {
    if (n == 6) return "six numbers xmin ymin zmin xmax ymax zmax with each min < max";
    std::size_t used = 0;
    try {
      x[n] = std::stod(tok, &used);
    } catch (...) {
      used = 0;
    }
    if (used != tok.size() || !std::isfinite(x[n])) return "six numbers xmin ymin zmin xmax ymax zmax with each min < max";
    ++n;
  }
  if (n != 6 || !(x[0] < x[3] && x[1] < x[4] && x[2] < x[5]))
    return "six numbers xmin ymin zmin xmax ymax zmax with each min < max";
  return "";
}
}  // namespace

const std::vector<ConfigKey>& Config::schema() {
  static const std::vector<ConfigKey> table = {
      make("sample.source", Kind::Text, "generate", "'generate' (sample diameters from sample.distribution) or the path of a grain CSV x,y,z,vx,vy,vz,wx,wy,wz,diameter (with world.walls = hopper, every grain centre at 0 <= z <= hopper.height inside the wall)"),
      int_key("sample.grains", "50000", 1, 20000000, "number of grains to generate"),
      choice_key("sample.distribution", "uniform", {"uniform", "lognormal", "uniform_volume"}, "distribution of grain diameters"),
      real_key("sample.cov_diameter", "0.4", 0, 0.8, Closed, "polydispersity: standard deviation / mean of the diameters"),
      real_key("sample.mean_diameter", "1", 0, kInf, MinOpen, "mean grain diameter (D; 1 by the choice of units)"),
      real_key("sample.density", "1", 0, kInf, MinOpen, "grain density (1 by the choice of units)"),
      int_key("sample.seed", "1", 0, kInt63, "seed of the random number generator (same seed, same sample)"),
      make("world.gravity", Kind::Vector, "0 0 -10", "gravitational acceleration vector (D, time units; 10 along -z by the choice of units)"),
      choice_key("world.walls", "hopper", {"hopper", "none", "box"}, "boundaries: the hopper, none (free grains), or the six planes of world.box"),
      make("world.box", Kind::Text, "-10 -10 -10 10 10 10", "xmin ymin zmin xmax ymax zmax of a box of six planes (D), used when world.walls = box"),
      real_key("hopper.outlet_diameter", "10", 0, kInf, MinOpen, "diameter of the circular outlet (D)"),
      real_key("hopper.angle", "70", 0, 90, BothOpen, "angle of the cone wall to the horizontal (degrees)"),
      real_key("hopper.height", "64", 0, kInf, MinOpen, "height of the inlet above the outlet (D)"),
      make("hopper.mesh", Kind::Path, "", "triangle mesh of the hopper (OBJ/STL, e.g. geometry/FILE); empty: the exact analytic cone"),
      real_key("hopper.removal_depth", "10", 0, kInf, MinOpen, "grains below z = -removal_depth (D) are removed and counted as discharged"),
      real_key("contact.kn", "1e5", 0, kInf, MinOpen, "normal spring stiffness k_n (force per overlap, units of density D^2 g)"),
      real_key("contact.kt", "1e5", 0, kInf, MinOpen, "tangential spring stiffness k_t (same units as contact.kn)"),
      real_key("contact.damping_ratio", "0.2", 0, 1, MaxOpen, "normal damping as a fraction of critical damping (dimensionless)"),
      real_key("contact.friction", "0.4", 0, 10, Closed, "grain-grain Coulomb friction coefficient (dimensionless)"),
      real_key("contact.wall_friction", "0.4", 0, 10, Closed, "grain-wall Coulomb friction coefficient (dimensionless)"),
      real_key("time.dt", "1e-5", 0, kInf, MinOpen, "time step of the discharge (simulated time; D = 1, g = 10)"),
      real_key("time.duration", "10", 0, kInf, Closed, "simulated time after the opening of the outlet"),
      real_key("fill.dt", "1.4e-4", 0, kInf, MinOpen, "time step of the filling stage (lowered to half the stability limit of the lightest grain when beyond it)"),
      real_key("fill.damping", "0.2", 0, kInf, Closed, "viscous drag rate per unit mass during filling only (1/time)"),
      real_key("fill.ke_threshold", "1e-3", 0, kInf, MinOpen, "kinetic energy per grain below which the packing counts as settled"),
      real_key("fill.max_time", "50", 0, kInf, MinOpen, "longest simulated filling time before giving up"),
      make("fill.state", Kind::Path, "", "where the settled packing is saved/loaded; empty: fill.h5 beside output.file"),
      choice_key("broadphase.strategy", "dbvt", {"dbvt", "sap", "brute", "grid"}, "candidate-pair search: Bullet DBVT, Bullet sweep-and-prune, brute force, uniform cell grid"),
      real_key("broadphase.skin", "0.2", 0, kInf, MinOpen, "Verlet skin added to the bounding boxes; pairs rebuilt after a grain moves skin/2 (D)"),
      make("output.file", Kind::Path, "run.h5", "the run file (HDF5); run.xdmf is written beside it"),
      real_key("output.interval", "0.002", 0, kInf, MinOpen, "time between frames inside [window_start, window_end]"),
      real_key("output.coarse_interval", "0.1", 0, kInf, MinOpen, "time between frames outside the window"),
      real_key("output.window_start", "5", 0, kInf, Closed, "start of the finely sampled window (time after the opening)"),
      real_key("output.window_end", "7", 0, kInf, Closed, "end of the finely sampled window (time after the opening)"),
      real_key("output.discharge_interval", "0.01", 0, kInf, MinOpen, "time between records of the discharge curve"),
      real_key("output.checkpoint_interval", "1", 0, kInf, MinOpen, "simulated time between checkpoints"),
      choice_key("output.precision", "float32", {"float32", "float64"}, "floating-point type of the frame datasets"),
      choice_key("output.eulerian", "off", {"off", "on"}, "in-situ Eulerian sampling: at every output.interval in the window, the fields `hopperflow analyze` computes from frames (MLS velocity and coordination, Gaussian solid fraction on the axis and the 8 half-planes, default analysis settings) are computed during the run and appended to /eulerian of run.h5 (docs/ANALYSIS.md)"),
      choice_key("output.window_frames", "auto", {"auto", "on", "off"}, "full frames every output.interval inside the window: auto = on without output.eulerian, off with it (frames then only every output.coarse_interval, for ParaView)"),
      int_key("run.threads", "2", 1, 256, "OpenMP threads"),
      real_key("hopper.mesh_smooth_angle", "10", 0, 90, Closed, "mesh walls: touches of one grain whose normals differ by less than this (degrees) are one contact (facets of a smooth surface); sharper creases keep one per face"),
      real_key("watchdog.max_overlap_fraction", "1", 0, 2, MinOpen, "the run stops (exit 4, post-mortem frame) when a contact overlaps by more than this fraction of the smaller radius (a wall contact: of the grain's radius; 1: a centre reaches the other surface); a start packing beyond it is refused; the study's law overlaps by about 0.002..0.12 of a radius (docs/RELIABILITY.md)"),
      int_key("watchdog.overlap_check_interval", "50", 1, 1e9, "steps between the watchdog's overlap checks (an extra pass over the pairs; a contact lasts hundreds of steps)"),
      real_key("watchdog.max_speed_factor", "10", 2, 1e9, Closed, "the run stops (exit 4, post-mortem frame) when a grain is faster than this many times the free-fall scale sqrt(v0^2 + 2 |g| L): v0 the fastest grain at the stage's start, L the world's longest fall (hopper: the diagonal of its box down to -hopper.removal_depth; box: its diagonal; none: |g| time.duration^2 / 2), never below sqrt(2 * 10 * 1); NaN or Inf always stops it"),
  };
  return table;
}

const std::map<std::string, ConfigValueCheck>& config_value_checks() {
  static const std::map<std::string, ConfigValueCheck> checks = {
      {"world.box", &check_box},
  };
  return checks;
}

void validate_cross_keys(const Config& c) {
  auto fail = [&](const std::string& key, const std::string& rule) {
    throw ConfigError("config: " + key + " = '" + c.str(key) + "': " + rule);
  };
  if (c.real("output.window_start") > c.real("output.window_end"))
    fail("output.window_start", "must be <= output.window_end = '" + c.str("output.window_end") + "'");
  if (c.real("output.interval") > c.real("output.coarse_interval"))
    fail("output.interval", "must be <= output.coarse_interval = '" + c.str("output.coarse_interval") + "'");
  if (c.str("output.eulerian") == "on" && c.str("world.walls") != "hopper")
    fail("output.eulerian", "samples the hopper's analysis grid; accepted: off, or world.walls = hopper");
  if (c.str("world.walls") == "hopper" && c.str("hopper.mesh").empty()) {
    // The analytic cone widens upwards by 2 H / tan(alpha) in diameter, so the inlet is wider than the
    // outlet for every L, H > 0 and alpha < 90 except where that width is lost in rounding against L
    // (alpha within ~1e-7 degrees of 90 and a huge L): the cone is then a cylinder, which the open
    // bound of hopper.angle excludes. Computed as Hopper::cone does it.
    const double outlet_r = 0.5 * c.real("hopper.outlet_diameter");
    const double widening = c.real("hopper.height") / std::tan(c.real("hopper.angle") * std::numbers::pi / 180.0);
    if (!(outlet_r + widening > outlet_r)) {
      std::ostringstream rule;
      // Below widening / epsilon the sum outlet_r + widening is certainly above outlet_r.
      rule << "the inlet (diameter hopper.outlet_diameter + 2 hopper.height / tan(hopper.angle), with hopper.height = '"
           << c.str("hopper.height") << "' and hopper.angle = '" << c.str("hopper.angle")
           << "') is not wider than the outlet in double precision; accepted: (0, "
           << 2 * widening / std::numeric_limits<double>::epsilon()
           << ") for this height and angle, or a smaller hopper.angle";
      fail("hopper.outlet_diameter", rule.str());
    }
  }
}

}  // namespace hf
