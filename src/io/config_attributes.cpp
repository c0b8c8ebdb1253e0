#include "io/config_attributes.hpp"

#include "core/version.hpp"
#include "io/h5.hpp"
#include "io/run_file_checksums.hpp"

namespace hf {

void write_config_attributes(hid_t group, const Config& config, const std::map<std::string, std::string>& provenance,
                             const std::string& path) {
  constexpr auto fixed = h5::Text::Fixed;
  for (const auto& [k, v] : config.values()) h5::write_string_attr(group, k, v, path, fixed);
  for (const auto& [k, v] : provenance) {
    if (config.values().count(k) || k == "version" || k == "seed" || k == "threads" || k == "checksum")
      throw IoError(path + ": provenance key '" + k + "' clashes with a /config attribute");
    h5::write_string_attr(group, k, v, path, fixed);
  }
  h5::write_string_attr(group, "version", version(), path, fixed);
  h5::write_string_attr(group, "seed", config.str("sample.seed"), path, fixed);
  h5::write_string_attr(group, "threads", config.str("run.threads"), path, fixed);
  seal_string_attributes(group, path);
}

void seal_string_attributes(hid_t group, const std::string& path) {
  h5::write_u64_attr(group, "checksum", attributes_checksum(h5::read_all_string_attrs(group, path)), path);
}

}  // namespace hf
