// `hopperflow bench step`: grain-steps per second of the whole step (pairs,
// forces, walls, integration), on a settled, plugged 50,000-grain hopper or on
// a generated packing of any size in a box, with the memory it holds and the
// bytes per grain-step it moves.
#include <omp.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

#include "bench/bench_options.hpp"
#include "bench/benchmarks.hpp"
#include "bench/box_walls.hpp"
#include "bench/memory_usage.hpp"
#include "bench/packing_cache.hpp"
#include "bench/step_traffic.hpp"
#include "io/grain_csv.hpp"
#include "sim/run_settings.hpp"
#include "sim/simulation.hpp"
#include "walls/hopper_walls.hpp"

namespace po = boost::program_options;

namespace hf::bench {

namespace {

constexpr std::size_t kMaxGrains = 10'000'000;

// The grains, their walls and the broadphase's world box: what a timed run starts from.
struct Scene {
  Particles grains;
  std::function<void(Simulation&)> add_walls;
  Vec3 world_min, world_max;
};

Scene hopper_scene(const std::string& packing, double outlet, double angle, double height) {
  Scene s;
  s.grains = read_grain_csv(packing);
  auto hopper = std::make_shared<Hopper>(Hopper::cone(outlet, angle, height));
  s.world_min = Vec3(-hopper->inlet_radius() - 2, -hopper->inlet_radius() - 2, -20);
  s.world_max = Vec3(hopper->inlet_radius() + 2, hopper->inlet_radius() + 2, hopper->top() + 20);
  s.add_walls = [hopper](Simulation& sim) {
    sim.add_wall(hopper->wall());
    sim.add_wall(Hopper::plug());
  };
  return s;
}

// dense_packing's cube, walled on the floor and the sides, open at the top;
// the world box as the broadphase bench sizes it.
Scene box_scene(std::size_t n, double cov, std::uint64_t seed, const std::string& cache) {
  Packing p = cached_dense_packing(n, cov, seed, cache);
  Scene s;
  s.grains = std::move(p.grains);
  const Vec3 lo = p.box_min, hi = p.box_max;
  const Vec3 margin = Vec3::Constant(0.25 * (hi - lo).maxCoeff() + 10);
  s.world_min = lo - margin;
  s.world_max = hi + margin;
  s.add_walls = [lo, hi](Simulation& sim) { add_box_walls(sim, lo, hi, true); };
  return s;
}

struct StepTiming {
  double seconds;
  double broadphase_seconds;
  std::uint64_t rebuilds;
  StepCounts counts;
  std::size_t resident_bytes;  // while the Simulation is alive, after the timed steps
};

StepTiming time_steps(const Scene& scene, const std::string& strategy, int warmup, int steps) {
  SimulationSettings s;  // the study's reference law: kn = kt = 1e5, gamma 0.2, mu 0.4, dt 1e-5
  s.broadphase.strategy = strategy;
  s.broadphase.world_min = scene.world_min;
  s.broadphase.world_max = scene.world_max;
  // The watchdog of `hopperflow run` at its defaults: its checks are part of the step's cost.
  s.watchdog = settings_from_config(Config()).watchdog;
  s.watchdog.drop_length = (scene.world_max - scene.world_min).norm();
  Simulation sim(scene.grains, s);
  scene.add_walls(sim);
  sim.advance(warmup);
  const SimulationStats before = sim.stats();
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps);
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const SimulationStats& a = sim.stats();
  const StepCounts counts{sim.grains().size(), a.pairs,           a.touching,
                          a.crossing_pairs,    a.wall_candidates, a.wall_touching};
  return {el, a.broadphase_seconds - before.broadphase_seconds, a.rebuilds - before.rebuilds, counts,
          current_rss_bytes()};
}

void print_traffic(const std::vector<TrafficTerm>& terms, std::size_t grains) {
  std::printf("\nbytes per grain-step moved by a step without a rebuild (STREAM's counting; see step_traffic.hpp):\n");
  for (const auto& t : terms)
    std::printf("  %-12s %-58s %8.1f\n", t.pass.c_str(), t.array.c_str(), t.bytes / static_cast<double>(grains));
  std::printf("  %-12s %-58s %8.1f\n", "total", "", total_bytes(terms) / static_cast<double>(grains));
}

}  // namespace

int step_main(int argc, char** argv) {
  const std::string default_packing = std::string(HOPPERFLOW_SOURCE_DIR) + "/../shared/peers/lammps/settled_50k.csv";
  std::string packing, threads_list, strategy, format, cache;
  int steps = 0, repeats = 0, warmup = 0;
  double outlet = 0, angle = 0, height = 0, cov = 0;
  std::size_t grains_wanted = 0;
  std::uint64_t seed = 0;
  po::options_description opts(
      "hopperflow bench step: whole-step speed on a settled, plugged hopper packing (default), or with --grains N\n"
      "on N grains of bench/packing_generator's dense random packing (volume fraction 0.5, at rest) in a box of\n"
      "plane walls (floor and sides), the same procedure for every N. Reports grain-steps/s, ns per grain-step,\n"
      "pairs and contacts per grain, the bytes per grain-step the step moves (computed from the engine's element\n"
      "sizes and these counts) with the GB/s that makes, and the process's peak resident memory per grain\n"
      "(getrusage ru_maxrss / N: generation and the input copy included; run one N per process). Options");
  opts.add_options()("help,h", "show this help")(
      "packing", po::value(&packing)->default_value(default_packing),
      "grain CSV (x,y,z,vx,vy,vz,wx,wy,wz,diameter) of a settled packing; default: the LAMMPS peer's 50,000 grains")(
      "outlet-diameter", po::value(&outlet)->default_value(10), "hopper outlet diameter L (D)")(
      "angle", po::value(&angle)->default_value(70), "hopper wall angle to the horizontal (degrees)")(
      "height", po::value(&height)->default_value(100), "hopper height (D); the peer's cone is drawn to z = 100")(
      "grains", po::value(&grains_wanted)->default_value(0),
      "0: step --packing in the hopper; N in [2, 10000000]: generate N grains instead (--packing and the hopper "
      "options are then unused)")(
      "cov", po::value(&cov)->default_value(0.4, "0.4"),
      "with --grains: diameter COV in [0, 2] (lognormal, mean 1; 0.4 as the peer's packing)")(
      "seed", po::value(&seed)->default_value(1), "with --grains: the packing's seed")(
      "packing-cache", po::value(&cache)->default_value(""),
      "with --grains: a folder where the generated packing is kept and read back bit for bit by later runs "
      "(a million grains take minutes to generate); empty: generate every time")(
      "steps", po::value(&steps)->default_value(2000), "timed steps per repeat (dt 1e-5), >= 1")(
      "warmup", po::value(&warmup)->default_value(200), "untimed steps first (first pair-list build), >= 0")(
      "repeats", po::value(&repeats)->default_value(3), "repeats per thread count, >= 1; the median is reported")(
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
  if (grains_wanted == 1 || grains_wanted > kMaxGrains) {
    std::cerr << "hopperflow bench step: --grains = " << grains_wanted << ": accepted 0 (the --packing) or [2, "
              << kMaxGrains << "]\n";
    return 2;
  }
  if (!(cov >= 0 && cov <= 2)) {
    std::cerr << "hopperflow bench step: --cov = " << cov << ": accepted [0, 2]\n";
    return 2;
  }
  if (grains_wanted == 0 && !std::filesystem::exists(packing)) {
    std::cerr << "hopperflow bench step: --packing '" << packing << "' does not exist\n";
    return 2;
  }
  std::vector<int> threads;
  try {
    threads = parse_thread_counts(threads_list);
  } catch (const std::exception&) {
    std::cerr << "hopperflow bench step: --threads '" << threads_list << "': comma-separated counts in [1, 256], e.g. 1,2\n";
    return 2;
  }

  try {
    const auto g0 = std::chrono::steady_clock::now();
    const Scene scene = grains_wanted > 0 ? box_scene(grains_wanted, cov, seed, cache)
                                          : hopper_scene(packing, outlet, angle, height);
    const double prepare_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
    const std::size_t n = scene.grains.size();
    const std::string source = grains_wanted > 0 ? "a generated box packing (cov " + std::to_string(cov) +
                                                       ", seed " + std::to_string(seed) + ")"
                                                 : packing;
    if (format == "csv")
      std::cout << "threads,grains,steps,repeats,grain_steps_per_s,ns_per_grain_step,ms_per_step,broadphase_share,"
                   "rebuilds,pairs,touching,wall_touching,crossing_pairs,wall_candidates,bytes_per_grain_step,"
                   "achieved_gb_s,peak_rss_bytes,peak_rss_bytes_per_grain,resident_bytes_per_grain\n";
    else
      std::printf("%zu grains from %s (ready in %.1f s), %d steps x %d repeats, broadphase %s\n"
                  "%7s %14s %9s %10s %10s %8s %8s %9s %10s %8s %10s\n",
                  n, source.c_str(), prepare_s, steps, repeats, strategy.c_str(), "threads", "grain-steps/s",
                  "ns/g-step", "ms/step", "broadphase", "rebuilds", "pairs/g", "touch/g", "B/g-step", "GB/s",
                  "RSS/g (B)");
    std::vector<TrafficTerm> traffic;
    for (int t : threads) {
      omp_set_num_threads(t);
      std::vector<double> secs, bp_share;
      StepTiming last{};
      for (int r = 0; r < repeats; ++r) {
        last = time_steps(scene, strategy, warmup, steps);
        secs.push_back(last.seconds);
        bp_share.push_back(last.broadphase_seconds / last.seconds);
      }
      const double s = median(secs);
      const double rate = n * double(steps) / s;
      traffic = step_traffic(last.counts);
      const double bytes_per_grain_step = total_bytes(traffic) / double(n);
      const double gb_s = bytes_per_grain_step * rate / 1e9;
      const std::size_t peak = peak_rss_bytes();
      const double dn = double(n);
      if (format == "csv")
        std::printf("%d,%zu,%d,%d,%.6g,%.6g,%.6g,%.4f,%lu,%zu,%zu,%zu,%zu,%zu,%.1f,%.4g,%zu,%.1f,%.1f\n", t, n, steps,
                    repeats, rate, 1e9 / rate, 1e3 * s / steps, median(bp_share),
                    static_cast<unsigned long>(last.rebuilds), last.counts.pairs, last.counts.touching,
                    last.counts.wall_touching, last.counts.crossing_pairs, last.counts.wall_candidates,
                    bytes_per_grain_step, gb_s, peak, peak / dn, last.resident_bytes / dn);
      else
        std::printf("%7d %14.3e %9.1f %10.3f %9.1f%% %8lu %8.2f %9.3f %10.1f %8.2f %10.0f\n", t, rate, 1e9 / rate,
                    1e3 * s / steps, 100 * median(bp_share), static_cast<unsigned long>(last.rebuilds),
                    last.counts.pairs / dn, last.counts.touching / dn, bytes_per_grain_step, gb_s, peak / dn);
      std::fflush(stdout);
    }
    if (format == "table") print_traffic(traffic, n);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow bench step: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace hf::bench
