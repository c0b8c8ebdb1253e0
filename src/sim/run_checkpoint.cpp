#include "sim/run_checkpoint.hpp"

#include <filesystem>

#include "io/h5.hpp"

namespace hf {

namespace {
void vec3s(hid_t g, const char* name, const std::vector<Vec3>& v, const std::string& f) {
  h5::write_dataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.size(), 3, v.data(), f);
}
void doubles(hid_t g, const char* name, const std::vector<double>& v, const std::string& f) {
  h5::write_dataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.size(), 0, v.data(), f);
}
void u64s(hid_t g, const char* name, const std::vector<std::uint64_t>& v, const std::string& f) {
  h5::write_dataset(g, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, v.size(), 0, v.data(), f);
}
void u32s(hid_t g, const char* name, const std::vector<std::uint32_t>& v, const std::string& f) {
  h5::write_dataset(g, name, H5T_STD_U32LE, H5T_NATIVE_UINT32, v.size(), 0, v.data(), f);
}
}  // namespace

void write_run_checkpoint(const std::string& path, const Simulation& sim, const TangentialHistory& h,
                          const RunCheckpoint& meta) {
  h5::quiet();
  const std::string tmp = path + ".tmp";
  {
    h5::Id file(h5::check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), tmp, "creating"), H5Fclose);
    h5::write_string_attr(file, "stage", meta.stage, tmp);
    h5::write_string_attr(file, "config_key", meta.config_key, tmp);
    h5::write_u64_attr(file, "step", sim.step_count(), tmp);
    h5::write_double_attr(file, "time", sim.time(), tmp);
    h5::write_u64_attr(file, "rebuilds", sim.rebuild_count(), tmp);
    h5::write_double_attr(file, "removed_mass", sim.removed_mass(), tmp);
    h5::write_double_attr(file, "initial_mass", meta.initial_mass, tmp);
    h5::write_u64_attr(file, "initial_grains", meta.initial_grains, tmp);
    const Particles& p = sim.grains();
    h5::write_u64_attr(file, "next_id", p.next_id, tmp);
    h5::Id g = h5::create_group(file, "grains", tmp);
    vec3s(g, "position", p.position, tmp);
    vec3s(g, "velocity", p.velocity, tmp);
    vec3s(g, "angular_velocity", p.angular_velocity, tmp);
    vec3s(g, "force", p.force, tmp);
    vec3s(g, "torque", p.torque, tmp);
    doubles(g, "radius", p.radius, tmp);
    doubles(g, "mass", p.mass, tmp);
    doubles(g, "inv_mass", p.inv_mass, tmp);
    doubles(g, "inv_inertia", p.inv_inertia, tmp);
    u32s(g, "id", p.id, tmp);
    u32s(g, "removed_ids", sim.removed_ids(), tmp);
    h5::Id hg = h5::create_group(file, "history", tmp);
    u64s(hg, "pair_keys", h.pair_keys, tmp);
    vec3s(hg, "pair_shear", h.pair_shear, tmp);
    u64s(hg, "wall_keys", h.wall_keys, tmp);
    vec3s(hg, "wall_shear", h.wall_shear, tmp);
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) h5::fail(tmp, "flushing");
  }
  std::filesystem::rename(tmp, path);
}

RunCheckpoint read_run_checkpoint(const std::string& path) {
  h5::quiet();
  h5::Id file(h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "opening checkpoint"), H5Fclose);
  RunCheckpoint c;
  c.stage = h5::read_string_attr(file, "stage", path);
  c.config_key = h5::read_string_attr(file, "config_key", path);
  c.step = h5::read_u64_attr(file, "step", path);
  c.state.step_count = c.step;
  c.state.time = h5::read_double_attr(file, "time", path);
  c.state.rebuilds_at_checkpoint = h5::read_u64_attr(file, "rebuilds", path);
  c.state.removed_mass = h5::read_double_attr(file, "removed_mass", path);
  c.initial_mass = h5::read_double_attr(file, "initial_mass", path);
  c.initial_grains = h5::read_u64_attr(file, "initial_grains", path);
  Particles& p = c.grains;
  p.next_id = static_cast<std::uint32_t>(h5::read_u64_attr(file, "next_id", path));
  h5::Id g = h5::open_group(file, "grains", path);
  p.position = h5::read_vec3s(g, "position", path);
  p.velocity = h5::read_vec3s(g, "velocity", path);
  p.angular_velocity = h5::read_vec3s(g, "angular_velocity", path);
  p.force = h5::read_vec3s(g, "force", path);
  p.torque = h5::read_vec3s(g, "torque", path);
  p.radius = h5::read_doubles(g, "radius", path);
  p.mass = h5::read_doubles(g, "mass", path);
  p.inv_mass = h5::read_doubles(g, "inv_mass", path);
  p.inv_inertia = h5::read_doubles(g, "inv_inertia", path);
  p.id = h5::read_ints<std::uint32_t>(g, "id", H5T_NATIVE_UINT32, path);
  c.state.removed_ids = h5::read_ints<std::uint32_t>(g, "removed_ids", H5T_NATIVE_UINT32, path);
  h5::Id hg = h5::open_group(file, "history", path);
  c.state.history.pair_keys = h5::read_ints<std::uint64_t>(hg, "pair_keys", H5T_NATIVE_UINT64, path);
  c.state.history.pair_shear = h5::read_vec3s(hg, "pair_shear", path);
  c.state.history.wall_keys = h5::read_ints<std::uint64_t>(hg, "wall_keys", H5T_NATIVE_UINT64, path);
  c.state.history.wall_shear = h5::read_vec3s(hg, "wall_shear", path);
  return c;
}

}  // namespace hf
