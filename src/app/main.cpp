#include <hdf5.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string_view>

#include "app/commands.hpp"
#include "broadphase/bullet_self_check.hpp"
#include "core/version.hpp"

namespace {
struct Command {
  const char* name;
  int (*main)(int, char**);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"run", hf::app::run_main, "fill a hopper, open it, discharge, write run.h5 (or integrate grains from a CSV)"},
    {"analyze", hf::app::analyze_main, "turn a run.h5 into the study's diagnostics (analysis.h5, summary.json)"},
    {"validate", hf::app::validate_main, "analytic contact benchmarks: measured vs exact, exit 1 on any failure"},
    {"bench", hf::app::bench_main, "performance tables: broadphase strategies, full step"},
    {"sweep", hf::app::sweep_main, "run the study's parametric series from a sweep file"},
    {"study", hf::app::study_main, "run every series of a study file, then the study table and the period fit"},
};

void usage(std::ostream& os) {
  os << "hopperflow " << hf::version() << " - DEM of granular discharge from conical hoppers\n\n"
     << "usage: hopperflow <command> [options]   (hopperflow <command> --help for its options)\n\ncommands:\n";
  for (const auto& c : kCommands) os << "  " << c.name << std::string(10 - std::strlen(c.name), ' ') << c.summary << '\n';
}
}  // namespace

int main(int argc, char** argv) {
  // OpenMP threads that spin at barriers steal the core their partner needs
  // whenever the machine is shared: measured here on a loaded 2-core machine,
  // 2 threads ran 5x slower than 1 with spinning, and at the speed of 1 with
  // sleeping. A step lasts milliseconds, so the few microseconds a sleeping
  // thread takes to wake are noise. libgomp reads the policy only at start-up,
  // hence the re-exec; a policy the user set is kept.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: then go on as we are
  }
  // HDF5 1.10 closes what is still open at exit and crashes (H5F__close_cb) on a file whose close
  // failed because its disk was full; every file here is closed by its owner, so the library's
  // exit handler has nothing to do but that crash.
  H5dont_atexit();
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << hf::version() << '\n';
    return 0;
  }
  try {
    hf::check_bullet_precision();
  } catch (const std::exception& e) {
    std::cerr << "hopperflow: " << e.what() << '\n';
    return 3;
  }
  for (const auto& c : kCommands)
    if (name == c.name) return c.main(argc - 1, argv + 1);
  std::cerr << "hopperflow: unknown command '" << name << "'\n\n";
  usage(std::cerr);
  return 2;
}
