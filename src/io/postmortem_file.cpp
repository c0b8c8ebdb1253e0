#include "io/postmortem_file.hpp"

#include <algorithm>
#include <filesystem>
#include <numeric>

#include "io/config_attributes.hpp"
#include "io/h5.hpp"

namespace hf {

namespace {

std::string numbered_path(const std::string& run_h5, int n) {
  const std::filesystem::path p(run_h5);
  const std::string suffix = n == 1 ? ".postmortem.h5" : ".postmortem." + std::to_string(n) + ".h5";
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

// Created exclusively, so that two failing runs beside one another cannot take the same name.
h5::Id create_free(const std::string& run_h5, std::string& path) {
  h5::quiet();
  for (int n = 1; n < 10000; ++n) {
    path = numbered_path(run_h5, n);
    if (std::filesystem::exists(path)) continue;
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
    if (f >= 0) return h5::Id(f, H5Fclose);
    if (!std::filesystem::exists(path)) h5::fail(path, "creating");
  }
  throw IoError(numbered_path(run_h5, 1) + ": 9999 post-mortem files beside it already; none written");
}

template <class T>
std::vector<T> by_order(const std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  return out;
}

}  // namespace

std::string write_postmortem(const std::string& run_h5, const Config& config,
                             const std::map<std::string, std::string>& provenance, const Particles& g,
                             const PostMortem& what) {
  std::string path;
  h5::Id file = create_free(run_h5, path);
  {
    h5::Id cfg = h5::create_group(file, "config", path);
    write_config_attributes(cfg, config, provenance, path);
  }
  {
    h5::Id pm = h5::create_group(file, "postmortem", path);
    h5::write_string_attr(pm, "stage", what.stage, path);
    h5::write_u64_attr(pm, "step", what.step, path);
    h5::write_double_attr(pm, "time", what.time, path);
    h5::write_string_attr(pm, "reason", what.reason, path);
    h5::write_string_attr(pm, "message", what.message, path);
  }
  std::vector<std::size_t> order(g.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return g.id[a] < g.id[b]; });
  const auto id = by_order(g.id, order);
  const auto position = by_order(g.position, order), velocity = by_order(g.velocity, order),
             angular_velocity = by_order(g.angular_velocity, order);
  const auto radius = by_order(g.radius, order);
  h5::Id grains = h5::create_group(file, "grains", path);
  h5::write_dataset(grains, "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, id.size(), 0, id.data(), path);
  h5::write_dataset(grains, "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, position.size(), 3, position.data(), path);
  h5::write_dataset(grains, "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, velocity.size(), 3, velocity.data(), path);
  h5::write_dataset(grains, "angular_velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, angular_velocity.size(), 3,
                    angular_velocity.data(), path);
  h5::write_dataset(grains, "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, radius.size(), 0, radius.data(), path);
  return path;
}

}  // namespace hf
