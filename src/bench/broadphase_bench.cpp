// `hopperflow bench broadphase`: every broadphase strategy on the same
// packings, side by side. Timings are reported, never asserted.
#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_options.hpp"
#include "bench/benchmarks.hpp"
#include "bench/box_walls.hpp"
#include "bench/packing_generator.hpp"
#include "broadphase/broadphase.hpp"
#include "broadphase/neighbor_list.hpp"
#include "sim/simulation.hpp"

namespace po = boost::program_options;

namespace hf::bench {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <class T>
std::vector<T> parse_list(const std::string& key, const std::string& text) {
  std::vector<T> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    std::istringstream is(item);
    T v;
    if (!(is >> v) || !is.eof()) throw std::invalid_argument("--" + key + ": '" + item + "' is not a valid entry");
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument("--" + key + ": empty list");
  return out;
}

struct Row {
  std::string strategy;
  std::size_t n = 0;
  double cov = 0;
  // Pair-search rows (median over repeats).
  bool searched = false;
  double build_s = 0, update_s = 0;
  std::size_t raw_build = 0, raw_update = 0, pairs = 0, bytes = 0;
  // Whole-simulation rows: settled packing and discharge.
  bool stepped = false;
  double settled_step_ms = 0, settled_share = 0, settled_steps_per_rebuild = 0;
  double discharge_step_ms = 0, discharge_share = 0, discharge_steps_per_rebuild = 0;
  std::size_t discharge_removed = 0;
};

struct Options {
  std::string format;
  std::vector<std::size_t> n;
  std::vector<double> cov;
  std::vector<std::string> strategies;
  int repeats;
  std::uint64_t seed;
  double skin, move, brute_max_n;
  std::size_t step_n;
  double step_cov;
  int settle_steps, measure_steps, discharge_steps;
};

BroadphaseOptions options_for(const std::string& strategy, const Packing& p) {
  BroadphaseOptions o;
  o.strategy = strategy;
  const Vec3 margin = Vec3::Constant(0.25 * (p.box_max - p.box_min).maxCoeff() + 10);
  o.world_min = p.box_min - margin;
  o.world_max = p.box_max + margin;
  return o;
}

// Every grain moved by `move` skins in a random direction (reproducible).
Particles moved_copy(const Particles& g, double distance, std::uint64_t seed) {
  Particles m = g;
  std::uint64_t s = seed;
  auto uniform = [&s]() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (auto& x : m.position) {
    const double cz = 2 * uniform() - 1, phi = 2 * M_PI * uniform(), sz = std::sqrt(1 - cz * cz);
    x += distance * Vec3(sz * std::cos(phi), sz * std::sin(phi), cz);
  }
  return m;
}

void search_rows(const Options& opt, const Packing& p, double cov, std::vector<Row>& rows, std::ostream& log) {
  const std::size_t n = p.grains.size();
  const Particles moved = moved_copy(p.grains, opt.move * opt.skin, opt.seed + 17);
  const GrainBounds first{p.grains.position, p.grains.radius, p.grains.id, 0.5 * opt.skin};
  const GrainBounds second{moved.position, moved.radius, moved.id, 0.5 * opt.skin};
  std::vector<CandidatePair> reference_first, reference_second;
  for (const auto& s : opt.strategies) {
    if (s == "brute" && static_cast<double>(n) > opt.brute_max_n) continue;
    Row r;
    r.strategy = s;
    r.n = n;
    r.cov = cov;
    r.searched = true;
    std::vector<double> build, update;
    std::vector<CandidatePair> raw, exact_first, exact_second;
    for (int rep = 0; rep < opt.repeats; ++rep) {
      auto bp = make_broadphase(options_for(s, p));
      auto t0 = Clock::now();
      bp->find_pairs(first, raw);
      build.push_back(seconds_since(t0));
      r.raw_build = raw.size();
      filter_and_sort_pairs(p.grains, opt.skin, raw, exact_first);
      t0 = Clock::now();
      bp->find_pairs(second, raw);
      update.push_back(seconds_since(t0));
      r.raw_update = raw.size();
      filter_and_sort_pairs(moved, opt.skin, raw, exact_second);
      r.bytes = bp->memory_bytes();
    }
    r.build_s = median(build);
    r.update_s = median(update);
    r.pairs = exact_first.size();
    // The whole point: every strategy must give the same exact pairs.
    if (reference_first.empty()) {
      reference_first = exact_first;
      reference_second = exact_second;
    } else if (exact_first != reference_first || exact_second != reference_second) {
      throw std::runtime_error("strategy " + s + " gives a different pair set at n = " + std::to_string(n));
    }
    log << "  " << s << ": build " << r.build_s << " s, update " << r.update_s << " s, " << r.pairs << " pairs\n";
    rows.push_back(r);
  }
}

SimulationSettings step_settings(const Particles& g, const std::string& strategy, const Packing& p, double skin) {
  SimulationSettings s;
  s.skin = skin;
  s.broadphase = options_for(strategy, p);
  // 25 steps per contact of the lightest pair: well inside the stability limit.
  s.dt = Simulation::shortest_contact_duration(g, s.grain_law) / 25;
  return s;
}

struct StepResult {
  double step_ms, share, steps_per_rebuild;
  std::size_t removed;
};

StepResult run_steps(Simulation& sim, int steps) {
  const auto r0 = sim.stats().rebuilds;
  const double b0 = sim.stats().broadphase_seconds;
  const auto t0 = Clock::now();
  sim.advance(static_cast<std::uint64_t>(steps));
  const double wall = seconds_since(t0);
  const double rebuilds = static_cast<double>(sim.stats().rebuilds - r0);
  return {1e3 * wall / steps, (sim.stats().broadphase_seconds - b0) / wall,
          rebuilds > 0 ? steps / rebuilds : static_cast<double>(steps), sim.removed_ids().size()};
}

void step_rows(const Options& opt, std::vector<Row>& rows, std::ostream& log) {
  Packing p = dense_packing(opt.step_n, opt.step_cov, opt.seed);
  log << "step runs: " << p.grains.size() << " grains, cov " << opt.step_cov << "; settling " << opt.settle_steps
      << " steps (grid, with drag)\n";
  // Settle once, with the reference-free grid (all strategies give the same states anyway).
  Particles settled;
  {
    auto s = step_settings(p.grains, "grid", p, opt.skin);
    s.drag = 2.0;  // 1/time: damps the fall into the box, filling only
    Simulation sim(p.grains, s);
    add_box_walls(sim, p.box_min, p.box_max, true);
    sim.advance(static_cast<std::uint64_t>(opt.settle_steps));
    settled = sim.grains();
    log << "  settled: kinetic energy per grain " << sim.grains().kinetic_energy() / settled.size() << ", t = "
        << sim.time() << "\n";
  }
  for (auto& g : settled.velocity) g.setZero();
  for (auto& g : settled.angular_velocity) g.setZero();
  for (const auto& strategy : opt.strategies) {
    if (strategy == "brute" && static_cast<double>(opt.step_n) > opt.brute_max_n) continue;
    Row* row = nullptr;
    for (auto& r : rows)
      if (r.strategy == strategy && r.n == opt.step_n && r.cov == opt.step_cov) row = &r;
    if (!row) {
      rows.push_back(Row{strategy, opt.step_n, opt.step_cov});
      row = &rows.back();
    }
    row->stepped = true;
    auto s = step_settings(settled, strategy, p, opt.skin);
    Simulation settled_sim(settled, s);
    add_box_walls(settled_sim, p.box_min, p.box_max, true);
    const StepResult a = run_steps(settled_sim, opt.measure_steps);
    row->settled_step_ms = a.step_ms;
    row->settled_share = a.share;
    row->settled_steps_per_rebuild = a.steps_per_rebuild;
    // Discharge: the floor removed, every grain started at 3 D/time downwards
    // (the outlet speed of a hopper a few diameters wide), grains 0.5 D below the floor
    // removed at rebuilds: the column falls out of the box, every grain moving
    // and some leaving, the broadphase's worst case.
    Particles start = settled_sim.grains();
    for (auto& v : start.velocity) v.z() -= 3.0;
    s.removal_z = p.box_min.z() - 0.5;
    Simulation discharge(start, s);
    add_box_walls(discharge, p.box_min, p.box_max, false);
    const StepResult b = run_steps(discharge, opt.discharge_steps);
    row->discharge_step_ms = b.step_ms;
    row->discharge_share = b.share;
    row->discharge_steps_per_rebuild = b.steps_per_rebuild;
    row->discharge_removed = b.removed;
    log << "  " << strategy << ": settled " << a.step_ms << " ms/step, share " << a.share << "; discharge "
        << b.step_ms << " ms/step, share " << b.share << ", " << b.removed << " removed\n";
  }
}

std::string fmt(double v, int prec) {
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

void print_csv(const std::vector<Row>& rows, std::ostream& os) {
  os << "strategy,n,cov,build_s,update_s,raw_pairs_build,raw_pairs_update,pairs,bytes,step_share,"
        "steps_per_rebuild,step_ms,discharge_step_share,discharge_steps_per_rebuild,discharge_step_ms\n";
  for (const auto& r : rows) {
    os << r.strategy << ',' << r.n << ',' << r.cov << ',';
    if (r.searched)
      os << fmt(r.build_s, 6) << ',' << fmt(r.update_s, 6) << ',' << r.raw_build << ',' << r.raw_update << ','
         << r.pairs << ',' << r.bytes << ',';
    else
      os << ",,,,,,";
    if (r.stepped)
      os << fmt(r.settled_share, 4) << ',' << fmt(r.settled_steps_per_rebuild, 4) << ',' << fmt(r.settled_step_ms, 5)
         << ',' << fmt(r.discharge_share, 4) << ',' << fmt(r.discharge_steps_per_rebuild, 4) << ','
         << fmt(r.discharge_step_ms, 5);
    else
      os << ",,,,,";
    os << '\n';
  }
}

void print_table(const std::vector<Row>& rows, std::ostream& os) {
  os << "| strategy | N | COV | build (s) | update (s) | raw pairs (build) | raw pairs (update) | exact pairs | memory (MB) |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : rows)
    if (r.searched)
      os << "| " << r.strategy << " | " << r.n << " | " << r.cov << " | " << fmt(r.build_s, 3) << " | "
         << fmt(r.update_s, 3) << " | " << r.raw_build << " | " << r.raw_update << " | " << r.pairs << " | "
         << fmt(r.bytes / 1e6, 3) << " |\n";
  bool any = false;
  for (const auto& r : rows) any |= r.stepped;
  if (!any) return;
  os << "\n| strategy | N | COV | settled: ms/step | steps/rebuild | rebuild share | discharge: ms/step | steps/rebuild | "
        "rebuild share | removed |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : rows)
    if (r.stepped)
      os << "| " << r.strategy << " | " << r.n << " | " << r.cov << " | " << fmt(r.settled_step_ms, 3) << " | "
         << fmt(r.settled_steps_per_rebuild, 3) << " | " << fmt(100 * r.settled_share, 3) << " % | "
         << fmt(r.discharge_step_ms, 3) << " | " << fmt(r.discharge_steps_per_rebuild, 3) << " | "
         << fmt(100 * r.discharge_share, 3) << " % | " << r.discharge_removed << " |\n";
}

}  // namespace

int broadphase_main(int argc, char** argv) {
  std::string n_list, cov_list, strategy_list;
  Options opt;
  po::options_description desc(
      "hopperflow bench broadphase: build/update time, pairs and memory of each broadphase strategy on random\n"
      "polydisperse packings (random sequential addition and overlap relaxation to volume fraction 0.5,\n"
      "diameters mean 1, lognormal for COV > 0 re-drawn"
      " below 0.2), then the whole-step share of the pair-list rebuilds on a settled box and a discharge.\n"
      "Options");
  std::string all;
  for (auto s : broadphase_strategies()) all += (all.empty() ? "" : ",") + std::string(s);
  desc.add_options()("help,h", "this text")
      ("format", po::value(&opt.format)->default_value("table"), "table (Markdown) | csv")
      ("n", po::value(&n_list)->default_value("5000,50000,200000"), "comma-separated grain counts")
      ("cov", po::value(&cov_list)->default_value("0,0.4,0.8"), "comma-separated diameter COVs, each in [0, 2]")
      ("strategies", po::value(&strategy_list)->default_value(all), "comma-separated strategies")
      ("repeats", po::value(&opt.repeats)->default_value(3), "repeats per measurement (median reported), >= 1")
      ("seed", po::value(&opt.seed)->default_value(1), "packing seed")
      ("skin", po::value(&opt.skin)->default_value(0.2, "0.2"), "neighbour-list skin (D), > 0")
      ("move", po::value(&opt.move)->default_value(0.25),
       "update: every grain moved this many skins in a random direction, in (0, 10]")
      ("brute-max-n", po::value(&opt.brute_max_n)->default_value(5000), "brute force only up to this N")
      ("step-n", po::value(&opt.step_n)->default_value(50000), "grains of the whole-step runs (0: skip them)")
      ("step-cov", po::value(&opt.step_cov)->default_value(0.0), "diameter COV of the whole-step runs")
      ("settle-steps", po::value(&opt.settle_steps)->default_value(4000), "steps settling the box (grid, with drag)")
      ("measure-steps", po::value(&opt.measure_steps)->default_value(2000), "steps measured on the settled box")
      ("discharge-steps", po::value(&opt.discharge_steps)->default_value(2500),
       "steps measured after the floor is removed (grains thrown down at 3 D/time)");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << desc << '\n';
      return 0;
    }
    if (opt.format != "table" && opt.format != "csv")
      throw std::invalid_argument("--format = '" + opt.format + "': not one of table | csv");
    opt.n = parse_list<std::size_t>("n", n_list);
    opt.cov = parse_list<double>("cov", cov_list);
    opt.strategies = parse_list<std::string>("strategies", strategy_list);
    for (auto n : opt.n)
      if (n < 2 || n > 10'000'000) throw std::invalid_argument("--n = " + std::to_string(n) + ": accepted [2, 1e7]");
    for (auto c : opt.cov)
      if (!(c >= 0 && c <= 2)) throw std::invalid_argument("--cov = " + fmt(c, 6) + ": accepted [0, 2]");
    for (const auto& s : opt.strategies)
      if (std::find(broadphase_strategies().begin(), broadphase_strategies().end(), s) == broadphase_strategies().end())
        throw std::invalid_argument("--strategies: '" + s + "' is not one of " + all);
    if (opt.repeats < 1) throw std::invalid_argument("--repeats = " + std::to_string(opt.repeats) + ": accepted >= 1");
    if (!(opt.skin > 0)) throw std::invalid_argument("--skin = " + fmt(opt.skin, 6) + ": accepted > 0");
    if (!(opt.move > 0 && opt.move <= 10)) throw std::invalid_argument("--move = " + fmt(opt.move, 6) + ": accepted (0, 10]");
    if (!(opt.step_cov >= 0 && opt.step_cov <= 2))
      throw std::invalid_argument("--step-cov = " + fmt(opt.step_cov, 6) + ": accepted [0, 2]");
    if (opt.settle_steps < 0 || opt.measure_steps < 1 || opt.discharge_steps < 1)
      throw std::invalid_argument("--settle-steps >= 0, --measure-steps >= 1, --discharge-steps >= 1");
  } catch (const std::exception& e) {
    std::cerr << "hopperflow bench broadphase: " << e.what() << "\n";
    return 2;
  }

  try {
    std::vector<Row> rows;
    for (auto n : opt.n)
      for (auto cov : opt.cov) {
        const auto t0 = Clock::now();
        const Packing p = dense_packing(n, cov, opt.seed);
        double dmin = 1e300, dmax = 0;
        for (double r : p.grains.radius) dmin = std::min(dmin, 2 * r), dmax = std::max(dmax, 2 * r);
        std::cerr << "packing n = " << n << ", cov = " << cov << ": volume fraction " << fmt(p.volume_fraction, 3)
                  << ", diameters " << fmt(dmin, 3) << " .. " << fmt(dmax, 3) << ", box " << fmt(p.box_max.x(), 4)
                  << ", generated in " << fmt(seconds_since(t0), 3) << " s\n";
        search_rows(opt, p, cov, rows, std::cerr);
      }
    if (opt.step_n > 0) step_rows(opt, rows, std::cerr);
    if (opt.format == "csv")
      print_csv(rows, std::cout);
    else
      print_table(rows, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow bench broadphase: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace hf::bench
