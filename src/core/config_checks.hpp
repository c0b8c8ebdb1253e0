#pragma once
#include <map>
#include <string>

#include "core/config.hpp"

namespace hf {

// Checks that relate several keys (output.window_start <= output.window_end, ...).
// Config::load() runs it after the file and all overrides; code that calls set() or
// apply_override() on a loaded Config must call it again. Throws ConfigError naming
// the first offending key, its value and the bound it breaks.
// Stage-specific checks (a mesh file exists, the hopper holds the grains) belong to the stages.
void validate_cross_keys(const Config& config);

// Value checks beyond what a key's Kind expresses (e.g. world.box: six numbers, min < max
// per axis). Each returns "" when the value is accepted, else a description of what is.
using ConfigValueCheck = std::string (*)(const std::string& value);
const std::map<std::string, ConfigValueCheck>& config_value_checks();

}  // namespace hf
