// `hopperflow sweep SWEEP.ini`: the study's parametric series. Each point is a separate
// `hopperflow run` then `hopperflow analyze` (child processes of this same binary, so a
// crash in one point does not take the series down), then the sweep table and figures. Locally
// (--scheduler local) one point after the other; on Slurm (--scheduler slurm) as one array job
// and a table job after it. --status tells each point's state from its files, whichever ran it.
#include <algorithm>
#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "core/config.hpp"
#include "sim/run_driver.hpp"
#include "sweep/child_process.hpp"
#include "sweep/point_marker.hpp"
#include "sweep/slurm_submission.hpp"
#include "sweep/sweep_plan.hpp"
#include "sweep/sweep_point.hpp"
#include "sweep/sweep_status.hpp"
#include "sweep/sweep_table.hpp"
#include "sweep_results.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

// "--sbatch-arg --mem=4G" as one token: program_options takes a next token that starts with
// '-' for an option, not for the value.
std::vector<std::string> joined_sbatch_args(int argc, char** argv) {
  std::vector<std::string> args;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--sbatch-arg" && a + 1 < argc)
      args.push_back(arg + "=" + argv[++a]);
    else
      args.push_back(arg);
  }
  return args;
}

}  // namespace

namespace {

// The series' table (analysis/src/sweep_results.hpp) from the points that have an analysis.
void write_results(const std::string& sweep_file, const hf::SweepPlan& plan, const std::vector<const hf::SweepPoint*>& points) {
  std::vector<hf::analysis::SeriesPoint> rows;
  for (const auto* p : points) rows.push_back({p->value, p->out_dir});
  std::vector<std::string> missing;
  const std::size_t n = hf::analysis::write_series_table(fs::path(sweep_file).stem().string(), plan.key, rows,
                                                         plan.out_root, &missing);
  std::cout << "table: " << (fs::path(plan.out_root) / "table.csv").string() << " and table.h5, " << n << " points";
  if (!missing.empty()) {
    std::cout << " (no analysis yet:";
    for (const auto& v : missing) std::cout << ' ' << v;
    std::cout << ')';
  }
  std::cout << '\n';
}

}  // namespace

int hf::app::sweep_main(int argc, char** argv) {
  std::string sweep_file, only, point, scheduler = "local";
  bool dry_run = false, skip_analysis = false, resume = false, status = false, table_only = false;
  std::vector<std::string> extra_sets;
  hf::SlurmOptions slurm;
  po::options_description opts("hopperflow sweep SWEEP.ini [options]: one run + analysis per value, then the table and figures");
  opts.add_options()("help,h", "show this help")("dry-run", po::bool_switch(&dry_run),
                                                  "print the commands, run nothing (Slurm: write the batch scripts, submit nothing)")(
      "only", po::value(&only), "run only the point with this value")(
      "resume", po::bool_switch(&resume),
      "continue points that have a checkpoint; skip finished ones (Slurm: submit only the points not finished)")(
      "no-analysis", po::bool_switch(&skip_analysis), "runs only: no analyze, no figures")(
      "set", po::value(&extra_sets)->composing(), "section.key=value for every run (repeatable), e.g. time.duration=7; each point's resulting config "
      "is checked before any run; not the sweep key, output.file or a key of a point's set.<value>")(
      "scheduler", po::value(&scheduler)->default_value("local"),
      "local: the points one after the other here; slurm: submit one job array (a task per point) and a job "
      "after it for the table and figures, print their job ids and return")(
      "status", po::bool_switch(&status),
      "print every point's state (finished, running with its progress, interrupted, failed with the last line "
      "of its log, not started) from its files; runs nothing")(
      "table-only", po::bool_switch(&table_only),
      "the step after the points: the state of every point, then the figures from the finished ones; runs no "
      "point; exit 1 when a point is not finished (the Slurm table job)")(
      "point", po::value(&point),
      "run the point with this value (its run, then its analysis) and nothing else: what each Slurm array task "
      "runs; exit 75 when another runner has the point");
  po::options_description slurm_opts("with --scheduler slurm");
  slurm_opts.add_options()("partition", po::value(&slurm.partition), "the partition of the jobs (default: the cluster's)")(
      "time", po::value(&slurm.time), "time limit of each task, HH:MM:SS or D-HH:MM:SS (default: the partition's); a "
      "task stopped by it writes a checkpoint, and --resume continues it")(
      "cpus-per-task", po::value(&slurm.cpus_per_task)->default_value("1"),
      "CPUs of each task, 1 to 256: the point's run.threads (results do not depend on it)")(
      "sbatch-arg", po::value(&slurm.sbatch_args)->composing(),
      "one more sbatch option for both jobs (repeatable), e.g. --sbatch-arg=--mem=4G, --sbatch-arg=--account=NAME");
  opts.add(slurm_opts);
  po::options_description hidden;
  hidden.add_options()("sweep", po::value(&sweep_file));
  po::positional_options_description pos;
  pos.add("sweep", 1);
  po::options_description all;
  all.add(opts).add(hidden);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(joined_sbatch_args(argc, argv)).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow sweep: " << e.what() << "\n\n" << opts;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << opts << "\nSweep file format and the files of each point: configs/sweeps/README.md\n";
    return 0;
  }
  if (sweep_file.empty()) {
    std::cerr << "hopperflow sweep: give a sweep file, e.g. configs/sweeps/angle.ini\n";
    return 2;
  }
  auto refuse = [](const std::string& why) {
    std::cerr << "hopperflow sweep: " << why << '\n';
    return 2;
  };
  if (scheduler != "local" && scheduler != "slurm")
    return refuse("--scheduler '" + scheduler + "': accepted: local, slurm");
  const bool on_slurm = scheduler == "slurm";
  if (status + table_only + !point.empty() > 1) return refuse("--status, --table-only and --point exclude each other");
  if (!point.empty() && (!only.empty() || on_slurm))
    return refuse("--point runs one point here; it goes with neither --only nor --scheduler slurm");
  for (const char* o : {"partition", "time", "cpus-per-task", "sbatch-arg"})
    if (vm.count(o) && !vm[o].defaulted() && !on_slurm)
      return refuse(std::string("--") + o + " '" +
                    (std::string(o) == "sbatch-arg" ? slurm.sbatch_args.front() : vm[o].as<std::string>()) +
                    "': only with --scheduler slurm");
  if (on_slurm && (status || table_only))
    return refuse(std::string(status ? "--status" : "--table-only") +
                  " reads the points' files, whichever scheduler ran them: give it without --scheduler");
  if (on_slurm) {
    try {
      hf::check_slurm_options(slurm);
    } catch (const std::exception& e) {
      return refuse(e.what());
    }
    for (const auto& s : extra_sets)
      if (s.substr(0, s.find('=')) == "run.threads")
        return refuse("--set '" + s + "': with --scheduler slurm each point's threads come from its allocation "
                      "(run.threads = SLURM_CPUS_PER_TASK); accepted: --cpus-per-task N");
  }
  hf::SweepPlan plan;
  try {
    plan = hf::read_sweep_plan(sweep_file);
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  const std::string& one = point.empty() ? only : point;
  if (!one.empty() && std::none_of(plan.points.begin(), plan.points.end(), [&](auto& p) { return p.value == one; }))
    return refuse(std::string(point.empty() ? "--only " : "--point ") + one + ": not one of the sweep's values (" +
                  plan.key + ")");
  std::vector<const hf::SweepPoint*> selected;
  for (const auto& p : plan.points)
    if (one.empty() || p.value == one) selected.push_back(&p);

  if (status) {
    std::vector<hf::PointStatus> statuses;
    for (const auto* p : selected) statuses.push_back(hf::point_status(*p, skip_analysis));
    std::cout << "sweep " << plan.key << " in " << plan.out_root << ":\n" << hf::status_table(plan, selected, statuses);
    return 0;
  }
  if (table_only) {
    const int problems = hf::write_sweep_table(plan, selected, {skip_analysis, dry_run}, std::cout);
    if (!skip_analysis && !dry_run) write_results(sweep_file, plan, selected);
    return problems ? 1 : 0;
  }

  // Every point that will run, with the common --set values (and on Slurm the threads of its
  // allocation), is checked as its run will check it (config, then the run's own input checks)
  // before the first one starts or is submitted: a bad combination refused at point 5 would
  // otherwise come after hours of points 1-4. A point another runner is running is refused too.
  std::vector<std::string> sets = extra_sets;
  if (on_slurm) sets.push_back("run.threads=" + slurm.cpus_per_task);
  std::vector<std::size_t> to_run;
  try {
    for (const auto* p : selected) {
      if (resume && hf::point_finished(*p, skip_analysis)) continue;
      // (--point finds out itself, with its own exit status, as a Slurm task must.)
      if (!dry_run && point.empty() && hf::point_lock_held(p->out_dir))
        throw hf::ConfigError("sweep point " + plan.key + " = " + p->value + " is running (" +
                              hf::point_lock_path(p->out_dir) + " is locked; see --status); wait for it to stop, or "
                              "stop it (Ctrl-C, scancel), before starting it again");
      const hf::Config c = hf::resolve_point_config(plan, *p, sets);
      // One point (a Slurm task, checked when submitted): its run checks its inputs itself, so
      // that a refusal is recorded in point.state, where the table job reports it.
      if (!point.empty()) continue;
      try {
        hf::check_run_inputs(c, resume && fs::exists(fs::path(p->out_dir) / "run.h5"));
      } catch (const std::exception& e) {
        throw hf::ConfigError("sweep point " + plan.key + " = " + p->value + " (run " + c.str("output.file") +
                              "): " + e.what());
      }
      to_run.push_back(static_cast<std::size_t>(p - plan.points.data()));
    }
  } catch (const std::exception& e) {
    std::cerr << "hopperflow sweep: " << e.what() << "\nhopperflow sweep: nothing run\n";
    return 2;
  }
  const std::string self = fs::canonical("/proc/self/exe").string();

  if (on_slurm) {
    hf::SlurmSweep job{fs::absolute(sweep_file).lexically_normal().string(), self, fs::current_path().string(),
                       to_run, extra_sets, skip_analysis, only};
    try {
      const hf::SlurmSubmission sub = hf::submit_slurm_sweep(plan, job, slurm, dry_run, std::cout);
      if (dry_run) return 0;
      const hf::SlurmFiles files = hf::slurm_files(plan);
      if (sub.array_job.empty()) {
        std::cout << "every point is finished: no array submitted\n";
      } else {
        std::cout << "array job " << sub.array_job << ": " << to_run.size() << " point" << (to_run.size() == 1 ? "" : "s");
        for (std::size_t t : to_run) std::cout << (t == to_run.front() ? " (" : ", ") << plan.key << " = " << plan.points[t].value << " as task " << t;
        std::cout << ")\n";
      }
      std::cout << "table job " << sub.table_job << (sub.array_job.empty() ? "" : ": after the array (afterany)")
                << ", the table and figures\n"
                << "points' outputs: " << fs::absolute(plan.out_root).string() << "/" << plan.key << "=VALUE/ (run.h5, "
                << "run.log, summary.json, point.state); figures: " << fs::absolute(plan.out_root).string() << "/figures/\n"
                << "Slurm logs: " << files.logs << "/; follow with: hopperflow sweep " << sweep_file << " --status\n";
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "hopperflow sweep: --scheduler slurm: " << e.what() << '\n';
      return 1;
    }
  }

  // Ctrl-C (or SIGTERM) reaches the running point, which checkpoints; then the series stops.
  hf::pass_stop_signals_to_children();
  const hf::PointRunOptions run_options{self, resume, skip_analysis, dry_run};
  if (!point.empty()) return hf::run_sweep_point(plan, *selected.front(), extra_sets, run_options, std::cout);
  for (const auto* p : selected) {
    hf::run_sweep_point(plan, *p, extra_sets, run_options, std::cout);
    if (hf::stop_requested()) break;
  }
  const int problems = hf::write_sweep_table(plan, selected, {skip_analysis, dry_run, !hf::stop_requested()}, std::cout);
  if (!skip_analysis && !dry_run) write_results(sweep_file, plan, selected);
  if (hf::stop_requested()) return 130;
  return problems ? 1 : 0;
}
