// hopperflow_synthetic_run: writes a run.h5 whose grains follow a prescribed periodic flow (a lattice
// filling the cone, velocity and coordination oscillating as a travelling wave), for the analysis
// benchmark (docs/ANALYSIS.md "Speed") and for trying the figures without a simulation.
#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "synthetic_run.hpp"

namespace po = boost::program_options;
using namespace hf::analysis;

int main(int argc, char** argv) {
  HopperGeometry hopper;
  PeriodicFlow flow;
  std::string out;
  double spacing = 1.09, jitter = 0.15, t0 = 5, dt = 0.002;
  int frames = 1000;
  bool single = true, force = false;
  po::options_description opts("usage: hopperflow_synthetic_run --out RUN.h5 [options]\n\noptions");
  // clang-format off
  opts.add_options()
    ("help,h", "show this help")
    ("out", po::value(&out)->required(), "run.h5 to write")
    ("force", po::bool_switch(&force), "overwrite an existing file")
    ("outlet-diameter", po::value(&hopper.outlet_diameter)->default_value(10), "hopper outlet diameter L (D)")
    ("angle", po::value(&hopper.angle_deg)->default_value(70), "wall angle to the horizontal (degrees)")
    ("height", po::value(&hopper.height)->default_value(64), "hopper height H (D); grains fill it")
    ("spacing", po::value(&spacing)->default_value(spacing), "lattice spacing (D); 1.09 gives about 50,000 grains in the reference hopper")
    ("jitter", po::value(&jitter)->default_value(jitter), "uniform random displacement of each lattice site (D)")
    ("frames", po::value(&frames)->default_value(frames), "frames to write")
    ("t0", po::value(&t0)->default_value(t0), "time of the first frame (window start)")
    ("dt", po::value(&dt)->default_value(dt), "frame interval")
    ("period", po::value(&flow.period)->default_value(0.1), "period of the oscillation")
    ("wave-speed", po::value(&flow.wave_speed)->default_value(-500), "travelling-wave speed along z (D/time, negative: downward)")
    ("lag", po::value(&flow.lag)->default_value(0.2), "velocity lag behind coordination (fraction of the period)")
    ("single-precision", po::value(&single)->default_value(single), "float32 positions and velocities");
  // clang-format on
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, opts), vm);
    if (vm.count("help")) {
      std::cout << opts << '\n';
      return 0;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "hopperflow_synthetic_run: " << e.what() << '\n';
    return 2;
  }
  if (std::filesystem::exists(out) && !force) {
    std::cerr << "hopperflow_synthetic_run: '" << out << "' exists (use --force)\n";
    return 2;
  }
  SyntheticRunSpec spec;
  spec.hopper = hopper;
  spec.spacing = spacing;
  spec.jitter = jitter;
  spec.frames = frames;
  spec.t0 = t0;
  spec.dt = dt;
  spec.flow = flow;
  spec.options.single_precision = single;
  spec.options.angular_velocity = false;
  const std::size_t n = write_periodic_run(out, spec);
  std::cerr << "wrote " << out << ": " << n << " grains, " << frames << " frames\n";
  return 0;
}
