#include "app/series_steps.hpp"

#include <filesystem>
#include <iostream>

#include "core/config.hpp"
#include "sim/run_driver.hpp"
#include "sweep/child_process.hpp"
#include "sweep/point_marker.hpp"
#include "sweep/sweep_status.hpp"
#include "sweep_results.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace hf::app {

namespace {
po::options_description slurm_option_group(SlurmOptions& slurm) {
  po::options_description g("with --scheduler slurm");
  g.add_options()("partition", po::value(&slurm.partition), "the partition of the jobs (default: the cluster's)")(
      "time", po::value(&slurm.time),
      "time limit of each task, HH:MM:SS or D-HH:MM:SS (default: the partition's); a "
      "task stopped by it writes a checkpoint, and --resume continues it")(
      "cpus-per-task", po::value(&slurm.cpus_per_task)->default_value("1"),
      "CPUs of each task, 1 to 256: the point's run.threads (results do not depend on it)")(
      "sbatch-arg", po::value(&slurm.sbatch_args)->composing(),
      "one more sbatch option for every job (repeatable), e.g. --sbatch-arg=--mem=4G, --sbatch-arg=--account=NAME");
  return g;
}
}  // namespace

void add_scheduling_options(po::options_description& opts, SchedulingOptions& o, const SchedulingHelp& help) {
  opts.add_options()("dry-run", po::bool_switch(&o.dry_run),
                     "print the commands, run nothing (Slurm: write the batch scripts, submit nothing)")(
      "resume", po::bool_switch(&o.resume),
      "continue points that have a checkpoint; skip finished ones (Slurm: submit only the points not finished)")(
      "set", po::value(&o.extra_sets)->composing(),
      "section.key=value for every run (repeatable), e.g. time.duration=7; each point's resulting config "
      "is checked before any run; not the sweep key, output.file or a key of a point's set.<value>")(
      "scheduler", po::value(&o.scheduler)->default_value("local"), help.scheduler.c_str())(
      "status", po::bool_switch(&o.status), help.status.c_str())("table-only", po::bool_switch(&o.table_only),
                                                                 help.table_only.c_str());
  opts.add(slurm_option_group(o.slurm));
}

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

int parse_command_line(int argc, char** argv, const std::string& command, const po::options_description& opts,
                       std::string& file, const std::string& footer, po::variables_map& vm) {
  po::options_description hidden;
  hidden.add_options()("file", po::value(&file));
  po::positional_options_description pos;
  pos.add("file", 1);
  po::options_description all;
  all.add(opts).add(hidden);
  try {
    po::store(po::command_line_parser(joined_sbatch_args(argc, argv)).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow " << command << ": " << e.what() << "\n\n" << opts;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << opts << '\n' << footer << '\n';
    return 0;
  }
  return -1;
}

std::string scheduling_refusal(const po::variables_map& vm, const SchedulingOptions& o) {
  if (o.scheduler != "local" && o.scheduler != "slurm") return "--scheduler '" + o.scheduler + "': accepted: local, slurm";
  const bool on_slurm = o.scheduler == "slurm";
  if (o.status && o.table_only) return "--status and --table-only exclude each other";
  for (const char* opt : {"partition", "time", "cpus-per-task", "sbatch-arg"})
    if (vm.count(opt) && !vm[opt].defaulted() && !on_slurm)
      return std::string("--") + opt + " '" +
             (std::string(opt) == "sbatch-arg" ? o.slurm.sbatch_args.front() : vm[opt].as<std::string>()) +
             "': only with --scheduler slurm";
  if (!on_slurm) return "";
  if (o.status || o.table_only)
    return std::string(o.status ? "--status" : "--table-only") +
           " reads the points' files, whichever scheduler ran them: give it without --scheduler";
  try {
    check_slurm_options(o.slurm);
  } catch (const std::exception& e) {
    return e.what();
  }
  for (const auto& s : o.extra_sets)
    if (s.substr(0, s.find('=')) == "run.threads")
      return "--set '" + s + "': with --scheduler slurm each point's threads come from its allocation "
             "(run.threads = SLURM_CPUS_PER_TASK); accepted: --cpus-per-task N";
  return "";
}

std::vector<std::string> run_sets(const SchedulingOptions& o) {
  std::vector<std::string> sets = o.extra_sets;
  if (o.scheduler == "slurm") sets.push_back("run.threads=" + o.slurm.cpus_per_task);
  return sets;
}

std::vector<std::size_t> points_to_run(const SweepPlan& plan, const std::vector<const SweepPoint*>& selected,
                                       const std::vector<std::string>& sets, bool resume, bool skip_analysis,
                                       bool dry_run, bool one_point) {
  std::vector<std::size_t> to_run;
  for (const auto* p : selected) {
    if (resume && point_finished(*p, skip_analysis)) continue;
    // (--point finds out itself, with its own exit status, as a Slurm task must.)
    if (!dry_run && !one_point && point_lock_held(p->out_dir))
      throw ConfigError("sweep point " + plan.key + " = " + p->value + " is running (" + point_lock_path(p->out_dir) +
                        " is locked; see --status); wait for it to stop, or "
                        "stop it (Ctrl-C, scancel), before starting it again");
    const Config c = resolve_point_config(plan, *p, sets);
    // One point (a Slurm task, checked when submitted): its run checks its inputs itself, so
    // that a refusal is recorded in point.state, where the table job reports it.
    if (one_point) continue;
    try {
      check_run_inputs(c, resume && fs::exists(fs::path(p->out_dir) / "run.h5"));
    } catch (const std::exception& e) {
      throw ConfigError("sweep point " + plan.key + " = " + p->value + " (run " + c.str("output.file") + "): " + e.what());
    }
    to_run.push_back(static_cast<std::size_t>(p - plan.points.data()));
  }
  return to_run;
}

int series_table_step(const std::string& series, const SweepPlan& plan, const std::vector<const SweepPoint*>& points,
                      const SweepTableOptions& o, std::ostream& out) {
  const int problems = write_sweep_table(plan, points, o, out);
  if (o.skip_analysis || o.dry_run) return problems;
  std::vector<analysis::SeriesPoint> rows;
  for (const auto* p : points) rows.push_back({p->value, p->out_dir});
  std::vector<std::string> missing;
  const std::size_t n = analysis::write_series_table(series, plan.key, rows, plan.out_root, &missing);
  out << "table: " << (fs::path(plan.out_root) / "table.csv").string() << " and table.h5, " << n << " points";
  if (!missing.empty()) {
    out << " (no analysis yet:";
    for (const auto& v : missing) out << ' ' << v;
    out << ')';
  }
  out << '\n';
  return problems;
}

int run_series_here(const std::string& series, const SweepPlan& plan, const std::vector<const SweepPoint*>& points,
                    const std::vector<std::string>& common_sets, const PointRunOptions& run, std::ostream& out) {
  for (const auto* p : points) {
    run_sweep_point(plan, *p, common_sets, run, out);
    if (stop_requested()) break;
  }
  return series_table_step(series, plan, points, {run.skip_analysis, run.dry_run, !stop_requested()}, out);
}

SlurmSubmission submit_series(const std::string& sweep_file, const SweepPlan& plan, const SlurmSweep& job,
                              const SlurmOptions& slurm, bool dry_run, std::ostream& out) {
  const SlurmSubmission sub = submit_slurm_sweep(plan, job, slurm, dry_run, out);
  if (dry_run) return sub;
  const SlurmFiles files = slurm_files(plan);
  const auto& to_run = job.tasks;
  if (sub.array_job.empty()) {
    out << "every point is finished: no array submitted\n";
  } else {
    out << "array job " << sub.array_job << ": " << to_run.size() << " point" << (to_run.size() == 1 ? "" : "s");
    for (std::size_t t : to_run)
      out << (t == to_run.front() ? " (" : ", ") << plan.key << " = " << plan.points[t].value << " as task " << t;
    out << ")\n";
  }
  out << "table job " << sub.table_job << (sub.array_job.empty() ? "" : ": after the array (afterany)")
      << ", the table and figures\n"
      << "points' outputs: " << fs::absolute(plan.out_root).string() << "/" << plan.key << "=VALUE/ (run.h5, "
      << "run.log, summary.json, point.state); figures: " << fs::absolute(plan.out_root).string() << "/figures/\n"
      << "Slurm logs: " << files.logs << "/; follow with: hopperflow sweep " << sweep_file << " --status\n";
  return sub;
}

}  // namespace hf::app
