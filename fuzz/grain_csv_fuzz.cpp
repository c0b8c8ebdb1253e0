// The grain CSV reader (sample.source) on arbitrary bytes; IoError is the documented refusal.
// Accepted grains must also come back bit for bit through write_grain_csv, as grain_csv.hpp
// promises (a packing written by `frame_to_packing` is read again as sample.source).
#include <cstdio>
#include <cstdlib>

#include "fuzz_input.hpp"
#include "io/grain_csv.hpp"
#include "io/io_error.hpp"

namespace {
[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "grain CSV: %s\n", what);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::size_t> lines;
  hf::Particles grains;
  try {
    grains = hf::read_grain_csv(hf::fuzz::write_input("grains.csv", data, size), 1.0, &lines);
  } catch (const hf::IoError&) {
    return 0;
  }
  if (lines.size() != grains.size()) finding("not one line number a grain");
  const std::string again = hf::fuzz::scratch_dir() + "/again.csv";
  hf::write_grain_csv(again, grains, /*overwrite=*/true);
  const hf::Particles back = hf::read_grain_csv(again);
  if (back.position != grains.position || back.velocity != grains.velocity ||
      back.angular_velocity != grains.angular_velocity || back.radius != grains.radius)
    finding("accepted grains do not read back the same through write_grain_csv");
  return 0;
}
