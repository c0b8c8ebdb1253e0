#include "synthetic_run.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace hf::analysis {

SyntheticRunWriter::SyntheticRunWriter(const std::string& path, const std::map<std::string, std::string>& config,
                                       const std::vector<double>& diameters, Options options)
    : file_(create_file(path)), options_(options) {
  {
    H5Id cfg = create_group(file_, "/config");
    for (const auto& [k, v] : config) write_string_attribute(cfg, k, v, !options.fixed_length_strings);
  }
  H5Id grains = create_group(file_, "/grains");
  write_doubles(grains, "diameter", diameters, {diameters.size()});
  frames_group_ = create_group(file_, "/frames");
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void SyntheticRunWriter::write_discharge(const DischargeRecord& record) {
  H5Id g = create_group(file_, "/discharge");
  write_doubles(g, "time", record.time, {record.time.size()});
  write_doubles(g, "grains_passed", record.grains_passed, {record.grains_passed.size()});
  write_doubles(g, "mass_passed", record.mass_passed, {record.mass_passed.size()});
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void SyntheticRunWriter::write_frame(double time, const std::vector<std::uint32_t>& id,
                                     const std::vector<double>& position, const std::vector<double>& velocity,
                                     const std::vector<std::uint16_t>& coordination) {
  char name[16];
  std::snprintf(name, sizeof name, "%06zu", frames_);
  H5Id g = create_group(frames_group_, name);
  write_double_attribute(g, "time", time);
  const hsize_t n = id.size();
  write_uint32(g, "id", id);
  write_doubles(g, "position", position, {n, 3}, options_.single_precision);
  write_doubles(g, "velocity", velocity, {n, 3}, options_.single_precision);
  if (options_.angular_velocity) write_doubles(g, "angular_velocity", std::vector<double>(3 * n, 0.0), {n, 3}, true);
  write_uint16(g, "coordination", coordination);
  ++frames_;
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

std::map<std::string, std::string> synthetic_config(const HopperGeometry& hopper, double window_start,
                                                    double window_end, double interval) {
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return std::string(b);
  };
  return {{"hopper.outlet_diameter", num(hopper.outlet_diameter)},
          {"hopper.angle", num(hopper.angle_deg)},
          {"hopper.height", num(hopper.height)},
          {"output.window_start", num(window_start)},
          {"output.window_end", num(window_end)},
          {"output.interval", num(interval)},
          {"sample.cov_diameter", "0"},
          {"version", "synthetic"},
          {"seed", "1"},
          {"threads", "1"}};
}

std::vector<std::array<double, 3>> lattice_in_cone(const HopperGeometry& hopper, double spacing, double jitter,
                                                   unsigned seed, double z_max, double wall_clearance) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<std::array<double, 3>> out;
  const double rmax = hopper.wall_radius(z_max);
  const int nxy = static_cast<int>(std::ceil(rmax / spacing)) + 1;
  for (int k = 0; (k + 0.5) * spacing < z_max; ++k)
    for (int j = -nxy; j <= nxy; ++j)
      for (int i = -nxy; i <= nxy; ++i) {
        const double x = i * spacing + u(rng), y = j * spacing + u(rng), z = (k + 0.5) * spacing + u(rng);
        const double s = hopper.angle_deg >= 90 ? 1.0 : std::sin(hopper.angle_deg * std::numbers::pi / 180);
        if (z > wall_clearance && z < z_max && (hopper.wall_radius(z) - std::hypot(x, y)) * s > wall_clearance)
          out.push_back({x, y, z});
      }
  return out;
}

double PeriodicFlow::speed(double z, double t) const {
  return speed_mean + speed_amplitude * std::sin(2 * std::numbers::pi * ((t - z / wave_speed) / period - lag));
}

double PeriodicFlow::coordination(double z, double t) const {
  return coordination_mean + coordination_amplitude * std::sin(2 * std::numbers::pi * ((t - z / wave_speed) / period));
}

std::uint16_t dithered_coordination(double c, std::uint32_t grain_id) {
  // A fixed offset per grain from the golden-ratio sequence: evenly spread in [0, 1).
  const double u = std::fmod(grain_id * 0.6180339887498949, 1.0);
  const double v = std::floor(c + u);
  return static_cast<std::uint16_t>(v < 0 ? 0 : v);
}

}  // namespace hf::analysis

namespace hf::analysis {

std::size_t write_periodic_run(const std::string& path, const SyntheticRunSpec& spec) {
  const auto sites = lattice_in_cone(spec.hopper, spec.spacing, spec.jitter, spec.seed, spec.hopper.height, 0.5);
  const std::size_t n = sites.size();
  const double window_end = spec.t0 + (spec.frames - 1) * spec.dt;
  SyntheticRunWriter w(path, synthetic_config(spec.hopper, spec.t0, window_end, spec.dt), std::vector<double>(n, 1.0),
                       spec.options);
  DischargeRecord d;
  for (int k = 0; k * 0.01 <= window_end + 0.01; ++k) {
    const double t = k * 0.01;
    d.time.push_back(t);
    d.mass_passed.push_back(t < 0.5 ? 0 : spec.discharge_rate * (t - 0.5));
    d.grains_passed.push_back(d.mass_passed.back() / (std::numbers::pi / 6));
  }
  w.write_discharge(d);
  std::vector<std::uint32_t> id(n);
  std::vector<double> pos(3 * n), vel(3 * n, 0.0);
  std::vector<std::uint16_t> coord(n);
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = static_cast<std::uint32_t>(i);
    for (int c = 0; c < 3; ++c) pos[3 * i + c] = sites[i][c];
  }
  for (int f = 0; f < spec.frames; ++f) {
    const double t = spec.t0 + f * spec.dt;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = sites[i][2];
      vel[3 * i + 2] = -spec.flow.speed(z, t);
      coord[i] = dithered_coordination(spec.flow.coordination(z, t), id[i]);
    }
    w.write_frame(t, id, pos, vel, coord);
  }
  return n;
}

}  // namespace hf::analysis
