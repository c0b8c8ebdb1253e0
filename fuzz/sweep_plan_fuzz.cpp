// The sweep file parser on arbitrary text, beside a copy of configs/reference.ini so that the
// `base = ../reference.ini` of the real sweep files resolves and every point's config is checked.
// ConfigError is the documented refusal.
#include <filesystem>

#include "core/config.hpp"
#include "fuzz_input.hpp"
#include "sweep/sweep_plan.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::filesystem::create_directories(hf::fuzz::scratch_dir() + "/configs");
  std::filesystem::copy_file(HOPPERFLOW_SOURCE_DIR "/configs/reference.ini",
                             hf::fuzz::scratch_dir() + "/configs/reference.ini");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    hf::read_sweep_plan(hf::fuzz::write_input("configs/sweeps/fuzz.ini", data, size));
  } catch (const hf::ConfigError&) {
  }
  return 0;
}
