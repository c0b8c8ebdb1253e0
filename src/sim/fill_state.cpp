#include "sim/fill_state.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/log.hpp"
#include "core/vec3_text.hpp"
#include "io/content_checksum.hpp"
#include "io/file_image.hpp"
#include "io/h5.hpp"
#include "walls/hopper_walls.hpp"

namespace hf {

namespace {
bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

constexpr const char* kChecksum = "content_checksum";

// What read_packing returns, in one fixed order (see io/content_checksum.hpp).
std::string packing_checksum(double density, const std::map<std::string, std::string>& info,
                             const std::vector<double>& diameter, const std::vector<Vec3>& x,
                             const std::vector<Vec3>& v, const std::vector<Vec3>& w) {
  ContentChecksum sum;
  sum.add(density), sum.add(info), sum.add(diameter), sum.add(x), sum.add(v), sum.add(w);
  return sum.hex();
}
}  // namespace

std::string fill_key(const Config& c) {
  ContentChecksum f;
  for (const auto& [k, v] : c.values()) {
    const bool counts = (starts(k, "sample.") || starts(k, "fill.") || starts(k, "hopper.") ||
                         starts(k, "contact.") || starts(k, "broadphase.") || k == "world.gravity") &&
                        k != "fill.state" && k != "hopper.removal_depth";
    if (counts) f.add_text(k + "=" + v + "\n");
  }
  if (!c.str("hopper.mesh").empty()) {
    std::ifstream in(resolve_mesh_path(c.str("hopper.mesh")), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    f.add_text(bytes.str());
  }
  return f.hex();
}

std::string fill_state_path(const Config& c) {
  if (!c.str("fill.state").empty()) return c.str("fill.state");
  const auto out = std::filesystem::path(c.str("output.file"));
  return (out.parent_path() / "fill.h5").string();
}

void write_fill_state(const std::string& path, const std::string& key, const FillResult& fill,
                      const std::map<std::string, std::string>& info, double density) {
  std::map<std::string, std::string> attrs = info;
  attrs["fill.key"] = key;
  write_packing(path, fill.grains, attrs, density);
}

void write_packing(const std::string& path, const Particles& p, const std::map<std::string, std::string>& info,
                   double density) {
  h5::quiet();
  std::string tmp;
  {
    if (info.count(kChecksum)) throw IoError(path + ": packing attribute '" + kChecksum + "' is the writer's own");
    std::vector<double> d(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) d[k] = 2 * p.radius[k];
    h5::Id file = file_image::create(path + ".in-memory");
    h5::write_double_attr(file, "density", density, path);
    for (const auto& [k, v] : info) h5::write_string_attr(file, k, v, path, h5::Text::Fixed);
    h5::write_string_attr(file, kChecksum,
                          packing_checksum(density, info, d, p.position, p.velocity, p.angular_velocity), path,
                          h5::Text::Fixed);
    h5::Id g = h5::create_group(file, "grains", path);
    h5::write_dataset(g, "diameter", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.size(), 0, d.data(), path);
    h5::write_dataset(g, "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, p.size(), 3, p.position.data(), path);
    h5::write_dataset(g, "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, p.size(), 3, p.velocity.data(), path);
    h5::write_dataset(g, "angular_velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, p.size(), 3,
                      p.angular_velocity.data(), path);
    tmp = file_image::save_temporary(file, path);
  }
  file_image::commit(tmp, path);
}

std::optional<FillState> read_fill_state(const std::string& path, const std::string& key, double density) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  {
    // The key before the grains: a packing of another config is not read at all.
    h5::quiet();
    h5::Id file(h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "opening"), H5Fclose);
    if (h5::read_all_string_attrs(file, path)["fill.key"] != key) return std::nullopt;
  }
  FillState s = read_packing(path, density);
  s.info.erase("fill.key");
  return s;
}

FillState read_packing(const std::string& path, double density) {
  h5::quiet();
  h5::Id file(h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "opening"), H5Fclose);
  h5::Id g = h5::open_group(file, "grains", path);
  const auto d = h5::read_doubles(g, "diameter", path);
  const auto x = h5::read_vec3s(g, "position", path);
  const auto v = h5::read_vec3s(g, "velocity", path);
  const auto w = h5::read_vec3s(g, "angular_velocity", path);
  if (x.size() != d.size() || v.size() != d.size() || w.size() != d.size())
    throw IoError(path + ": /grains datasets of different lengths");
  auto info = h5::read_all_string_attrs(file, path);
  const auto written = info.find(kChecksum);
  if (written != info.end()) {
    const std::string sum = written->second;
    info.erase(written);
    const std::string read = packing_checksum(h5::read_double_attr(file, "density", path), info, d, x, v, w);
    if (read != sum)
      throw IoError(path + ": damaged: what it holds sums to " + read + ", not to the " + sum +
                    " it was written with (bits changed on disk); not loaded");
  } else if (info.count("fill.key")) {
    log_warning(path + ": a fill packing written without a checksum (before format 2): read as it is, not verified");
  }
  FillState s;
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (!(d[k] > 0) || !std::isfinite(d[k]))
      throw IoError(path + ": /grains/diameter[" + std::to_string(k) + "] = " + fmt(d[k]) + " is not finite and > 0");
    // A NaN here would reach the run as a blow-up of its first step, not as the bad input it is.
    for (const auto& [name, value] : {std::pair<const char*, const Vec3&>{"position", x[k]}, {"velocity", v[k]},
                                      {"angular_velocity", w[k]}})
      if (!value.allFinite())
        throw IoError(path + ": /grains/" + name + "[" + std::to_string(k) + "] = " + fmt(value) + " is not finite");
    s.grains.add(x[k], d[k], density, v[k], w[k]);
  }
  s.info = std::move(info);
  return s;
}

}  // namespace hf
