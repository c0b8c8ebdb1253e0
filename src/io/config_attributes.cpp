#include "io/config_attributes.hpp"

#include "core/version.hpp"
#include "io/h5.hpp"

namespace hf {

void write_config_attributes(hid_t group, const Config& config, const std::map<std::string, std::string>& provenance,
                             const std::string& path) {
  for (const auto& [k, v] : config.values()) h5::write_string_attr(group, k, v, path);
  for (const auto& [k, v] : provenance) {
    if (config.values().count(k) || k == "version" || k == "seed" || k == "threads")
      throw IoError(path + ": provenance key '" + k + "' clashes with a /config attribute");
    h5::write_string_attr(group, k, v, path);
  }
  h5::write_string_attr(group, "version", version(), path);
  h5::write_string_attr(group, "seed", config.str("sample.seed"), path);
  h5::write_string_attr(group, "threads", config.str("run.threads"), path);
}

}  // namespace hf
