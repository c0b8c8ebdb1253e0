// `hopperflow bench step`: grain-steps per second of the whole step (pairs,
// forces, walls, integration) on a settled, plugged 50,000-grain hopper.
#include <omp.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bench/benchmarks.hpp"
#include "io/grain_csv.hpp"
#include "sim/simulation.hpp"
#include "walls/hopper_walls.hpp"

namespace po = boost::program_options;

namespace hf::bench {

namespace {

std::vector<int> parse_int_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    std::size_t used = 0;
    const int t = std::stoi(item, &used);
    if (used != item.size() || t < 1 || t > 256) throw std::invalid_argument(item);
    out.push_back(t);
  }
  if (out.empty()) throw std::invalid_argument(s);
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct StepTiming {
  double seconds;
  double broadphase_seconds;
  std::uint64_t rebuilds;
  std::size_t pairs, touching, wall_touching;
};

StepTiming time_steps(const Particles& grains, const Hopper& hopper, const std::string& strategy, int warmup,
                      int steps) {
  SimulationSettings s;  // the study's reference law: kn = kt = 1e5, gamma 0.2, mu 0.4, dt 1e-5
  s.broadphase.strategy = strategy;
  s.broadphase.world_min = Vec3(-hopper.inlet_radius() - 2, -hopper.inlet_radius() - 2, -20);
  s.broadphase.world_max = Vec3(hopper.inlet_radius() + 2, hopper.inlet_radius() + 2, hopper.top() + 20);
  Simulation sim(grains, s);
  sim.add_wall(hopper.wall());
  sim.add_wall(Hopper::plug());
  sim.advance(warmup);
  const SimulationStats before = sim.stats();
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps);
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const SimulationStats& after = sim.stats();
  return {el, after.broadphase_seconds - before.broadphase_seconds, after.rebuilds - before.rebuilds, after.pairs,
          after.touching, after.wall_touching};
}

}  // namespace

int step_main(int argc, char** argv) {
  const std::string default_packing = std::string(HOPPERFLOW_SOURCE_DIR) + "/../shared/peers/lammps/settled_50k.csv";
  std::string packing, threads_list, strategy, format;
  int steps = 0, repeats = 0, warmup = 0;
  double outlet = 0, angle = 0, height = 0;
  po::options_description opts("hopperflow bench step: whole-step speed on a settled, plugged hopper packing");
  opts.add_options()("help,h", "show this help")(
      "packing", po::value(&packing)->default_value(default_packing),
      "grain CSV (x,y,z,vx,vy,vz,wx,wy,wz,diameter) of a settled packing; default: the LAMMPS peer's 50,000 grains")(
      "outlet-diameter", po::value(&outlet)->default_value(10), "hopper outlet diameter L (D)")(
      "angle", po::value(&angle)->default_value(70), "hopper wall angle to the horizontal (degrees)")(
      "height", po::value(&height)->default_value(100), "hopper height (D); the peer's cone is drawn to z = 100")(
      "steps", po::value(&steps)->default_value(2000), "timed steps per repeat (dt 1e-5)")(
      "warmup", po::value(&warmup)->default_value(200), "untimed steps first (first pair-list build)")(
      "repeats", po::value(&repeats)->default_value(3), "repeats per thread count; the median is reported")(
      "threads", po::value(&threads_list)->default_value("1,2"), "comma-separated OpenMP thread counts")(
      "strategy", po::value(&strategy)->default_value("dbvt"), "broadphase strategy: dbvt | sap | brute | grid")(
      "format", po::value(&format)->default_value("table"), "table | csv");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, opts), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow bench step: " << e.what() << "\n\n" << opts;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << opts;
    return 0;
  }
  if (steps < 1 || repeats < 1 || warmup < 0 || (format != "table" && format != "csv")) {
    std::cerr << "hopperflow bench step: --steps and --repeats must be >= 1, --warmup >= 0, --format table|csv\n";
    return 2;
  }
  if (!(outlet > 0) || !(angle > 0 && angle < 90) || !(height > 0)) {
    std::cerr << "hopperflow bench step: --outlet-diameter and --height must be > 0, --angle in (0, 90) degrees\n";
    return 2;
  }
  if (!std::filesystem::exists(packing)) {
    std::cerr << "hopperflow bench step: --packing '" << packing << "' does not exist\n";
    return 2;
  }
  std::vector<int> threads;
  try {
    threads = parse_int_list(threads_list);
  } catch (const std::exception&) {
    std::cerr << "hopperflow bench step: --threads '" << threads_list << "': comma-separated counts in [1, 256], e.g. 1,2\n";
    return 2;
  }

  try {
    const Particles grains = read_grain_csv(packing);
    const Hopper hopper = Hopper::cone(outlet, angle, height);
    if (format == "csv")
      std::cout << "threads,grains,steps,repeats,grain_steps_per_s,ms_per_step,broadphase_share,rebuilds,pairs,"
                   "touching,wall_touching\n";
    else
      std::printf("%zu grains from %s, %d steps x %d repeats, broadphase %s\n%8s %16s %12s %11s %9s %9s %9s\n",
                  grains.size(), packing.c_str(), steps, repeats, strategy.c_str(), "threads", "grain-steps/s",
                  "ms/step", "broadphase", "rebuilds", "pairs", "contacts");
    for (int t : threads) {
      omp_set_num_threads(t);
      std::vector<double> secs, bp_share;
      StepTiming last{};
      for (int r = 0; r < repeats; ++r) {
        last = time_steps(grains, hopper, strategy, warmup, steps);
        secs.push_back(last.seconds);
        bp_share.push_back(last.broadphase_seconds / last.seconds);
      }
      const double s = median(secs);
      const double rate = grains.size() * double(steps) / s;
      if (format == "csv")
        std::printf("%d,%zu,%d,%d,%.6g,%.6g,%.4f,%lu,%zu,%zu,%zu\n", t, grains.size(), steps, repeats, rate,
                    1e3 * s / steps, median(bp_share), static_cast<unsigned long>(last.rebuilds), last.pairs,
                    last.touching, last.wall_touching);
      else
        std::printf("%8d %16.3e %12.3f %10.1f%% %9lu %9zu %9zu\n", t, rate, 1e3 * s / steps, 100 * median(bp_share),
                    static_cast<unsigned long>(last.rebuilds), last.pairs, last.touching);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::cerr << "hopperflow bench step: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace hf::bench
