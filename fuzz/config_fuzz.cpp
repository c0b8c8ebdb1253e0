// The INI config with every key, range and cross-key check (Config::load), on arbitrary text.
// ConfigError is the documented refusal; anything else escaping, or a crash, is a finding.
// An accepted config must also load back from its to_ini(), as config.hpp promises: a refusal
// there escapes as an uncaught ConfigError, a changed value aborts.
#include <cstdio>
#include <cstdlib>

#include "core/config.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hf::Config config;
  try {
    config = hf::Config::load(hf::fuzz::write_input("config.ini", data, size));
  } catch (const hf::ConfigError&) {
    return 0;
  }
  const std::string ini = config.to_ini();
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(ini.data());
  if (hf::Config::load(hf::fuzz::write_input("again.ini", bytes, ini.size())).values() != config.values()) {
    std::fprintf(stderr, "config accepted, but its to_ini() loads back to other values\n");
    std::abort();
  }
  return 0;
}
