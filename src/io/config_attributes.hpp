#pragma once
#include <hdf5.h>

#include <map>
#include <string>

#include "core/config.hpp"

namespace hf {

// The provenance every output file carries on `group` (run.h5's /config, the post-mortem
// frame's): one string attribute per resolved config value, named `section.key`, the extra
// `provenance` strings, and `version` (git describe), `seed` and `threads`, all fixed-length (no
// global heap: it has no checksum, and damage there crashes HDF5 1.10); then their checksum
// (seal_string_attributes). Throws IoError naming `path` when a provenance key clashes with one
// of those or with `checksum`.
void write_config_attributes(hid_t group, const Config& config, const std::map<std::string, std::string>& provenance,
                             const std::string& path);

// Writes the u64 attribute `checksum` of `group` (/config, /eulerian): attributes_checksum
// (io/run_file_checksums.hpp) of its string attributes as they read back. Call it again after
// changing any of them.
void seal_string_attributes(hid_t group, const std::string& path);

}  // namespace hf
