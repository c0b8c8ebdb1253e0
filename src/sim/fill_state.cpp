#include "sim/fill_state.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/vec3_text.hpp"
#include "io/h5.hpp"
#include "walls/hopper_walls.hpp"

namespace hf {

namespace {
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  }
};
bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
}  // namespace

std::string fill_key(const Config& c) {
  Fnv f;
  for (const auto& [k, v] : c.values()) {
    const bool counts = (starts(k, "sample.") || starts(k, "fill.") || starts(k, "hopper.") ||
                         starts(k, "contact.") || starts(k, "broadphase.") || k == "world.gravity") &&
                        k != "fill.state" && k != "hopper.removal_depth";
    if (counts) f.add(k + "=" + v + "\n");
  }
  if (!c.str("hopper.mesh").empty()) {
    std::ifstream in(resolve_mesh_path(c.str("hopper.mesh")), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    f.add(bytes.str());
  }
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << f.h;
  return os.str();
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
  const std::string tmp = path + ".tmp";
  {
    h5::Id file(h5::check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), tmp, "creating"), H5Fclose);
    h5::write_double_attr(file, "density", density, tmp);
    for (const auto& [k, v] : info) h5::write_string_attr(file, k, v, tmp);
    h5::Id g = h5::create_group(file, "grains", tmp);
    std::vector<double> d(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) d[k] = 2 * p.radius[k];
    h5::write_dataset(g, "diameter", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.size(), 0, d.data(), tmp);
    h5::write_dataset(g, "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, p.size(), 3, p.position.data(), tmp);
    h5::write_dataset(g, "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, p.size(), 3, p.velocity.data(), tmp);
    h5::write_dataset(g, "angular_velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, p.size(), 3,
                      p.angular_velocity.data(), tmp);
  }
  std::filesystem::rename(tmp, path);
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
  s.info = h5::read_all_string_attrs(file, path);
  return s;
}

}  // namespace hf
