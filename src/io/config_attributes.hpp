#pragma once
#include <hdf5.h>

#include <map>
#include <string>

#include "core/config.hpp"

namespace hf {

// The provenance every output file carries on `group` (run.h5's /config, the post-mortem
// frame's): one string attribute per resolved config value, named `section.key`, the extra
// `provenance` strings, and `version` (git describe), `seed` and `threads`. Throws IoError
// naming `path` when a provenance key clashes with one of those.
void write_config_attributes(hid_t group, const Config& config, const std::map<std::string, std::string>& provenance,
                             const std::string& path);

}  // namespace hf
