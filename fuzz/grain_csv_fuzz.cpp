// The grain CSV reader (sample.source) on arbitrary bytes; IoError is the documented refusal.
#include "fuzz_input.hpp"
#include "io/grain_csv.hpp"
#include "io/io_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::size_t> lines;
  try {
    const hf::Particles grains = hf::read_grain_csv(hf::fuzz::write_input("grains.csv", data, size), 1.0, &lines);
    if (lines.size() != grains.size()) __builtin_trap();  // the header promises one line number a grain
  } catch (const hf::IoError&) {
  }
  return 0;
}
