#include "io/checkpoint.hpp"

#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "core/log.hpp"
#include "core/version.hpp"
#include "io/content_checksum.hpp"
#include "io/file_image.hpp"
#include "io/h5.hpp"

namespace hf {
namespace {

// Format 2 adds the content checksum and HDF5's own metadata checksums; format 1 files (no
// checksum) are still read, with a warning that they cannot be verified.
constexpr const char* kFormat = "hopperflow-checkpoint-2";
constexpr const char* kFormatWithoutChecksum = "hopperflow-checkpoint-1";
constexpr const char* kChecksum = "content_checksum";

// Everything the reader returns, in one fixed order: what it recomputes must match what was written.
std::string content_checksum(const Checkpoint& c) {
  ContentChecksum sum;
  sum.add(c.stage), sum.add(c.time), sum.add(c.step), sum.add(c.config_ini);
  const Particles& p = c.particles;
  sum.add(static_cast<std::uint64_t>(p.next_id));
  sum.add(p.position), sum.add(p.velocity), sum.add(p.angular_velocity), sum.add(p.force), sum.add(p.torque);
  sum.add(p.radius), sum.add(p.mass), sum.add(p.inv_mass), sum.add(p.inv_inertia), sum.add(p.id);
  sum.add(c.history_keys), sum.add(c.history_values);
  sum.add(c.extra), sum.add(c.real_arrays), sum.add(c.int_arrays), sum.add(c.vec3_arrays);
  return sum.hex();
}

void check_name(const std::string& name, const std::string& path) {
  if (name.empty() || name.find('/') != std::string::npos || name == ".")
    throw IoError(path + ": checkpoint array name '" + name + "' must be non-empty and without '/'");
}

void write_vec3s(hid_t g, const std::string& name, const std::vector<Vec3>& v, const std::string& path) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  h5::write_dataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.size(), 3, v.data(), path);
}
void write_doubles(hid_t g, const std::string& name, const std::vector<double>& v, const std::string& path) {
  h5::write_dataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.size(), 0, v.data(), path);
}
void write_u64s(hid_t g, const std::string& name, const std::vector<std::uint64_t>& v, const std::string& path) {
  h5::write_dataset(g, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, v.size(), 0, v.data(), path);
}

void build(hid_t file, const std::string& path, const Checkpoint& c) {
  h5::write_string_attr(file, "format", kFormat, path, h5::Text::Fixed);
  h5::write_string_attr(file, kChecksum, content_checksum(c), path, h5::Text::Fixed);
  h5::write_string_attr(file, "version", version(), path, h5::Text::Fixed);
  h5::write_string_attr(file, "stage", c.stage, path, h5::Text::Fixed);
  h5::write_double_attr(file, "time", c.time, path);
  h5::write_u64_attr(file, "step", c.step, path);
  h5::write_u64_attr(file, "next_id", c.particles.next_id, path);
  h5::write_string_dataset(file, "config_ini", c.config_ini, path, h5::Text::Fixed);

  const Particles& p = c.particles;
  {
    h5::Id g = h5::create_group(file, "particles", path);
    write_vec3s(g, "position", p.position, path);
    write_vec3s(g, "velocity", p.velocity, path);
    write_vec3s(g, "angular_velocity", p.angular_velocity, path);
    write_vec3s(g, "force", p.force, path);
    write_vec3s(g, "torque", p.torque, path);
    write_doubles(g, "radius", p.radius, path);
    write_doubles(g, "mass", p.mass, path);
    write_doubles(g, "inv_mass", p.inv_mass, path);
    write_doubles(g, "inv_inertia", p.inv_inertia, path);
    h5::write_dataset(g, "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, p.id.size(), 0, p.id.data(), path);
  }
  {
    h5::Id g = h5::create_group(file, "history", path);
    write_u64s(g, "keys", c.history_keys, path);
    write_vec3s(g, "values", c.history_values, path);
  }
  {
    h5::Id g = h5::create_group(file, "extra", path);
    for (const auto& [k, v] : c.extra) {
      check_name(k, path);
      h5::write_string_dataset(g, k, v, path, h5::Text::Fixed);
    }
  }
  {
    h5::Id g = h5::create_group(file, "real_arrays", path);
    for (const auto& [k, v] : c.real_arrays) check_name(k, path), write_doubles(g, k, v, path);
  }
  {
    h5::Id g = h5::create_group(file, "int_arrays", path);
    for (const auto& [k, v] : c.int_arrays) check_name(k, path), write_u64s(g, k, v, path);
  }
  {
    h5::Id g = h5::create_group(file, "vec3_arrays", path);
    for (const auto& [k, v] : c.vec3_arrays) check_name(k, path), write_vec3s(g, k, v, path);
  }
}

// A writer killed before its rename leaves `path.tmp-PID` behind, as large as a checkpoint; once a
// newer checkpoint is in place, those of processes that no longer exist are of no use.
void remove_temporaries_of_dead_writers(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string prefix = p.filename().string() + ".tmp-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(p.parent_path().empty() ? fs::path(".") : p.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) fs::remove(e.path(), ec);
  }
}

// The checkpoint about to be replaced becomes the previous one. A hard link keeps `path` in place
// throughout; where the file system has none, a rename leaves a moment with only the previous
// and the temporary on disk, which checkpoint_exists and the readers' fallback cover.
void keep_as_previous(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) return;
  const std::string previous = previous_checkpoint_path(path);
  std::error_code ec;
  fs::remove(previous, ec);
  fs::create_hard_link(path, previous, ec);
  if (ec && std::rename(path.c_str(), previous.c_str()) != 0)
    throw IoError(path + ": cannot keep it as " + previous + " before replacing it");
}

}  // namespace

std::string previous_checkpoint_path(const std::string& path) {
  const std::string ext = ".h5";
  const bool h5 = path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  return h5 ? path.substr(0, path.size() - ext.size()) + ".previous.h5" : path + ".previous";
}

bool checkpoint_exists(const std::string& path) {
  return std::filesystem::exists(path) || std::filesystem::exists(previous_checkpoint_path(path));
}

void remove_checkpoints(const std::string& path) {
  std::filesystem::remove(path);
  std::filesystem::remove(previous_checkpoint_path(path));
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  h5::quiet();
  const Particles& p = c.particles;
  const std::size_t n = p.size();
  if (p.velocity.size() != n || p.angular_velocity.size() != n || p.force.size() != n || p.torque.size() != n ||
      p.radius.size() != n || p.mass.size() != n || p.inv_mass.size() != n || p.inv_inertia.size() != n ||
      p.id.size() != n)
    throw IoError(path + ": checkpoint of particles whose arrays differ in length");
  if (c.history_keys.size() != c.history_values.size())
    throw IoError(path + ": checkpoint history has " + std::to_string(c.history_keys.size()) + " keys and " +
                  std::to_string(c.history_values.size()) + " values");
  std::string tmp;
  {
    h5::Id file = file_image::create(path + ".in-memory");
    build(file, path, c);
    tmp = file_image::save_temporary(file, path);
  }
  try {
    keep_as_previous(path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  file_image::commit(tmp, path);
  remove_temporaries_of_dead_writers(path);
}

Checkpoint read_checkpoint(const std::string& path) {
  h5::quiet();
  if (!std::filesystem::exists(path)) throw IoError(path + ": no such checkpoint");
  h5::Id file(h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "opening checkpoint"), H5Fclose);
  const std::string format = H5Aexists(file, "format") > 0 ? h5::read_string_attr(file, "format", path) : "";
  if (format != kFormat && format != kFormatWithoutChecksum)
    throw IoError(path + ": not a hopperflow checkpoint (no format attribute '" + std::string(kFormat) + "')");
  Checkpoint c;
  c.stage = h5::read_string_attr(file, "stage", path);
  c.time = h5::read_double_attr(file, "time", path);
  c.step = h5::read_u64_attr(file, "step", path);
  c.config_ini = h5::read_string_dataset(file, "config_ini", path);

  Particles& p = c.particles;
  p.next_id = static_cast<std::uint32_t>(h5::read_u64_attr(file, "next_id", path));
  {
    h5::Id g = h5::open_group(file, "particles", path);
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
  }
  const std::size_t n = p.position.size();
  if (p.velocity.size() != n || p.angular_velocity.size() != n || p.force.size() != n || p.torque.size() != n ||
      p.radius.size() != n || p.mass.size() != n || p.inv_mass.size() != n || p.inv_inertia.size() != n ||
      p.id.size() != n)
    throw IoError(path + ": /particles arrays differ in length");
  for (std::uint32_t id : p.id)
    if (id >= p.next_id) throw IoError(path + ": grain id " + std::to_string(id) + " not below next_id");
  {
    h5::Id g = h5::open_group(file, "history", path);
    c.history_keys = h5::read_ints<std::uint64_t>(g, "keys", H5T_NATIVE_UINT64, path);
    c.history_values = h5::read_vec3s(g, "values", path);
    if (c.history_keys.size() != c.history_values.size()) throw IoError(path + ": /history keys and values differ in length");
  }
  {
    h5::Id g = h5::open_group(file, "extra", path);
    for (const auto& name : h5::child_names(g, path)) c.extra[name] = h5::read_string_dataset(g, name, path);
  }
  {
    h5::Id g = h5::open_group(file, "real_arrays", path);
    for (const auto& name : h5::child_names(g, path)) c.real_arrays[name] = h5::read_doubles(g, name, path);
  }
  {
    h5::Id g = h5::open_group(file, "int_arrays", path);
    for (const auto& name : h5::child_names(g, path))
      c.int_arrays[name] = h5::read_ints<std::uint64_t>(g, name, H5T_NATIVE_UINT64, path);
  }
  {
    h5::Id g = h5::open_group(file, "vec3_arrays", path);
    for (const auto& name : h5::child_names(g, path)) c.vec3_arrays[name] = h5::read_vec3s(g, name, path);
  }
  if (format == kFormatWithoutChecksum) {
    log_warning(path + ": a checkpoint of format 1, without a checksum: read as it is, not verified");
    return c;
  }
  const std::string written = h5::read_string_attr(file, kChecksum, path), read = content_checksum(c);
  if (written != read)
    throw IoError(path + ": damaged: what it holds sums to " + read + ", not to the " + written +
                  " it was written with (bits changed on disk); not loaded");
  return c;
}

}  // namespace hf
