// `hopperflow sweep SWEEP.ini`: the study's parametric series. Each point is a separate
// `hopperflow run` then `hopperflow analyze` (child processes of this same binary, so a
// crash in one point does not take the series down), then the sweep table and figures. Locally
// (--scheduler local) one point after the other; on Slurm (--scheduler slurm) as one array job
// and a table job after it. --status tells each point's state from its files, whichever ran it.
// The steps themselves are app/series_steps.hpp, which `hopperflow study` runs for each series.
#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "app/series_steps.hpp"
#include "sweep/child_process.hpp"
#include "sweep/sweep_status.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

int hf::app::sweep_main(int argc, char** argv) {
  std::string sweep_file, only, point;
  bool skip_analysis = false;
  SchedulingOptions o;
  po::options_description opts("hopperflow sweep SWEEP.ini [options]: one run + analysis per value, then the table and figures");
  opts.add_options()("help,h", "show this help")("only", po::value(&only), "run only the point with this value")(
      "no-analysis", po::bool_switch(&skip_analysis), "runs only: no analyze, no figures")(
      "point", po::value(&point),
      "run the point with this value (its run, then its analysis) and nothing else: what each Slurm array task "
      "runs; exit 75 when another runner has the point");
  add_scheduling_options(
      opts, o,
      {"local: the points one after the other here; slurm: submit one job array (a task per point) and a job "
       "after it for the table and figures, print their job ids and return",
       "print every point's state (finished, running with its progress, interrupted, failed with the last line "
       "of its log, not started) from its files; runs nothing",
       "the step after the points: the state of every point, then the figures from the finished ones; runs no "
       "point; exit 1 when a point is not finished (the Slurm table job)"});
  po::variables_map vm;
  const char* footer = "Sweep file format and the files of each point: configs/sweeps/README.md";
  if (const int rc = parse_command_line(argc, argv, "sweep", opts, sweep_file, footer, vm); rc >= 0) return rc;
  if (sweep_file.empty()) {
    std::cerr << "hopperflow sweep: give a sweep file, e.g. configs/sweeps/angle.ini\n";
    return 2;
  }
  auto refuse = [](const std::string& why) {
    std::cerr << "hopperflow sweep: " << why << '\n';
    return 2;
  };
  const bool on_slurm = o.scheduler == "slurm";
  if (o.status + o.table_only + !point.empty() > 1) return refuse("--status, --table-only and --point exclude each other");
  if (!point.empty() && (!only.empty() || on_slurm))
    return refuse("--point runs one point here; it goes with neither --only nor --scheduler slurm");
  if (const std::string why = scheduling_refusal(vm, o); !why.empty()) return refuse(why);
  hf::SweepPlan plan;
  try {
    plan = hf::read_sweep_plan(sweep_file);
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  const std::string series = fs::path(sweep_file).stem().string();
  const std::string& one = point.empty() ? only : point;
  std::vector<const hf::SweepPoint*> selected;
  std::string accepted;
  for (const auto& p : plan.points) {
    if (one.empty() || p.value == one) selected.push_back(&p);
    accepted += (accepted.empty() ? "" : " ") + p.value;
  }
  // A point is named by its value as the sweep file spells it, not by its index.
  if (!one.empty() && selected.empty())
    return refuse(std::string(point.empty() ? "--only " : "--point ") + one + ": not one of the sweep's values of " +
                  plan.key + " (accepted, as the sweep file spells them: " + accepted + ")");

  if (o.status) {
    std::vector<hf::PointStatus> statuses;
    for (const auto* p : selected) statuses.push_back(hf::point_status(*p, skip_analysis));
    std::cout << "sweep " << plan.key << " in " << plan.out_root << ":\n" << hf::status_table(plan, selected, statuses);
    return 0;
  }
  if (o.table_only) return series_table_step(series, plan, selected, {skip_analysis, o.dry_run}, std::cout) ? 1 : 0;

  std::vector<std::size_t> to_run;
  try {
    to_run = points_to_run(plan, selected, run_sets(o), o.resume, skip_analysis, o.dry_run, !point.empty());
  } catch (const std::exception& e) {
    std::cerr << "hopperflow sweep: " << e.what() << "\nhopperflow sweep: nothing run\n";
    return 2;
  }
  const std::string self = fs::canonical("/proc/self/exe").string();

  if (on_slurm) {
    const hf::SlurmSweep job{fs::absolute(sweep_file).lexically_normal().string(), self, fs::current_path().string(),
                             to_run, o.extra_sets, skip_analysis, only};
    try {
      submit_series(sweep_file, plan, job, o.slurm, o.dry_run, std::cout);
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "hopperflow sweep: --scheduler slurm: " << e.what() << '\n';
      return 1;
    }
  }

  // Ctrl-C (or SIGTERM) reaches the running point, which checkpoints; then the series stops.
  hf::pass_stop_signals_to_children();
  const hf::PointRunOptions run_options{self, o.resume, skip_analysis, o.dry_run};
  if (!point.empty()) return hf::run_sweep_point(plan, *selected.front(), o.extra_sets, run_options, std::cout);
  const int problems = run_series_here(series, plan, selected, o.extra_sets, run_options, std::cout);
  if (hf::stop_requested()) return 130;
  return problems ? 1 : 0;
}
