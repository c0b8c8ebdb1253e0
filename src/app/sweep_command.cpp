// `hopperflow sweep SWEEP.ini`: the study's parametric series. Each point is a separate
// `hopperflow run` then `hopperflow analyze` (child processes of this same binary, so a
// crash in one point does not take the series down), then the sweep figures.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "core/config.hpp"
#include "sim/run_driver.hpp"
#include "sweep/sweep_plan.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

int run_child(const std::vector<std::string>& args, bool dry_run) {
  for (const auto& a : args) std::cout << a << ' ';
  std::cout << std::endl;
  if (dry_run) return 0;
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

int hf::app::sweep_main(int argc, char** argv) {
  std::string sweep_file, only;
  bool dry_run = false, skip_analysis = false, resume = false;
  std::vector<std::string> extra_sets;
  po::options_description opts("hopperflow sweep SWEEP.ini [options]: one run + analysis per value, then the figures");
  opts.add_options()("help,h", "show this help")("dry-run", po::bool_switch(&dry_run),
                                                  "print the commands, run nothing")(
      "only", po::value(&only), "run only the point with this value")(
      "resume", po::bool_switch(&resume), "continue points that have a checkpoint; skip finished ones")(
      "no-analysis", po::bool_switch(&skip_analysis), "runs only: no analyze, no figures")(
      "set", po::value(&extra_sets)->composing(), "section.key=value for every run (repeatable), e.g. time.duration=7; each point's resulting config "
      "is checked before any run; not the sweep key, output.file or a key of a point's set.<value>");
  po::options_description hidden;
  hidden.add_options()("sweep", po::value(&sweep_file));
  po::positional_options_description pos;
  pos.add("sweep", 1);
  po::options_description all;
  all.add(opts).add(hidden);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow sweep: " << e.what() << "\n\n" << opts;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << opts << "\nSweep file format: configs/sweeps/README.md\n";
    return 0;
  }
  if (sweep_file.empty()) {
    std::cerr << "hopperflow sweep: give a sweep file, e.g. configs/sweeps/angle.ini\n";
    return 2;
  }
  hf::SweepPlan plan;
  try {
    plan = hf::read_sweep_plan(sweep_file);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow sweep: " << e.what() << '\n';
    return 2;
  }
  if (!only.empty() && std::none_of(plan.points.begin(), plan.points.end(), [&](auto& p) { return p.value == only; })) {
    std::cerr << "hopperflow sweep: --only " << only << ": not one of the sweep's values (" << plan.key << ")\n";
    return 2;
  }
  auto selected = [&](const hf::SweepPoint& p) { return only.empty() || p.value == only; };
  auto finished = [&](const hf::SweepPoint& p) { return fs::exists(fs::path(p.out_dir) / "summary.json"); };
  // Every point that will run, with the common --set values, is checked as its run will check it
  // (config, then the run's own input checks) before the first one starts: a bad combination
  // refused at point 5 would otherwise come after hours of points 1-4.
  try {
    for (const auto& p : plan.points) {
      if (!selected(p) || (resume && finished(p))) continue;
      const hf::Config c = hf::resolve_point_config(plan, p, extra_sets);
      try {
        hf::check_run_inputs(c, resume && fs::exists(fs::path(p.out_dir) / "run.h5"));
      } catch (const std::exception& e) {
        throw hf::ConfigError("sweep point " + plan.key + " = " + p.value + " (run " + c.str("output.file") +
                              "): " + e.what());
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "hopperflow sweep: " << e.what() << "\nhopperflow sweep: nothing run\n";
    return 2;
  }
  const std::string self = fs::canonical("/proc/self/exe").string();
  std::vector<std::string> summaries;
  int failures = 0;
  for (const auto& p : plan.points) {
    if (!selected(p)) continue;
    const fs::path run_h5 = fs::path(p.out_dir) / "run.h5", summary = fs::path(p.out_dir) / "summary.json";
    if (!(resume && finished(p))) {
      std::vector<std::string> args = {self, "run", plan.base_config, "--out", p.out_dir};
      for (const auto& s : hf::point_assignments(p, extra_sets)) args.insert(args.end(), {"--set", s});
      if (resume && fs::exists(run_h5)) args.push_back("--resume");
      if (int rc = run_child(args, dry_run); rc != 0) {
        std::cerr << "hopperflow sweep: point " << plan.key << " = " << p.value << " failed (exit " << rc << ")\n";
        ++failures;
        continue;
      }
      std::vector<std::string> analyze = {self, "analyze", run_h5.string(), "--out",
                                          (fs::path(p.out_dir) / "analysis.h5").string(), "--summary", summary.string()};
      analyze.insert(analyze.end(), plan.analyze_args.begin(), plan.analyze_args.end());
      if (!skip_analysis && run_child(analyze, dry_run) != 0) {
        ++failures;
        continue;
      }
    }
    summaries.push_back(summary.string());
  }
  if (!skip_analysis && !summaries.empty()) {
    std::vector<std::string> args = {"/usr/bin/python3", std::string(HOPPERFLOW_SOURCE_DIR) + "/analysis/plots/sweep_figures.py"};
    args.insert(args.end(), summaries.begin(), summaries.end());
    args.insert(args.end(), {"--param", plan.key, "--out", (fs::path(plan.out_root) / "figures").string()});
    if (run_child(args, dry_run) != 0) ++failures;
  }
  return failures ? 1 : 0;
}
