// `hopperflow study STUDY.ini`: every series of the study, each as `hopperflow sweep` runs it
// (app/series_steps.hpp), then the study step: all series' rows in OUT/study_table.csv and .h5,
// the period fit T = c k_n^a H^b (period_fit.json) and the study figures. Locally the series run
// one after the other; on Slurm each series is its array and table job, and one study job waits
// for every table job (afterany). Every point of every series is checked before the first starts.
#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "app/series_steps.hpp"
#include "period_fit_output.hpp"
#include "study_table.hpp"
#include "sweep/child_process.hpp"
#include "sweep/slurm_study.hpp"
#include "sweep/study_plan.hpp"
#include "sweep/sweep_status.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

std::vector<const hf::SweepPoint*> every_point(const hf::SweepPlan& plan) {
  std::vector<const hf::SweepPoint*> all;
  for (const auto& p : plan.points) all.push_back(&p);
  return all;
}

// The study step (the Slurm study job, and the local study after its series): how many points of
// each series finished, the study table and fit from those that have an analysis, the figures.
// The number of problems: points not finished, a table that could not be written, failed figures.
int study_step(const hf::StudyPlan& plan, const std::string& study_file, bool dry_run, std::ostream& out) {
  int problems = 0;
  std::vector<hf::analysis::StudySeries> series;
  for (const auto& s : plan.series) {
    hf::analysis::StudySeries rows{s.name, s.plan.key, {}};
    std::size_t finished = 0;
    for (const auto& p : s.plan.points) {
      rows.points.push_back({p.value, p.out_dir});
      if (!dry_run && hf::point_status(p).state == hf::PointState::Finished) ++finished;
    }
    if (!dry_run) {
      const std::size_t n = s.plan.points.size();
      out << "series " << s.name << ": " << finished << " of " << n << " points finished";
      if (finished < n) out << " (hopperflow sweep " << s.file << " --status tells the others)";
      out << '\n';
      problems += static_cast<int>(n - finished);
    }
    series.push_back(std::move(rows));
  }
  const fs::path dir(plan.out_root);
  const std::vector<std::string> figures = {
      "/usr/bin/python3", std::string(HOPPERFLOW_SOURCE_DIR) + "/analysis/plots/study_figures.py", "--table",
      (dir / "study_table.csv").string(), "--fit", (dir / "period_fit.json").string(), "--out", (dir / "figures").string()};
  auto echo = [&] {
    for (const auto& a : figures) out << a << ' ';
    out << std::endl;
  };
  if (dry_run) {
    out << "study step: " << (dir / "study_table.csv").string() << ", study_table.h5 and period_fit.json from every "
        << "series' finished points (" << study_file << "), then\n";
    echo();
    return 0;
  }
  hf::analysis::StudyTable t;
  try {
    t = hf::analysis::write_study_table(series, plan.out_root);
  } catch (const std::exception& e) {
    out << "hopperflow study: the study table: " << e.what() << '\n';
    return problems + 1;
  }
  out << "study table: " << (dir / "study_table.csv").string() << " and study_table.h5, " << t.rows << " rows";
  if (!t.missing.empty()) {
    out << " (no analysis yet:";
    for (const auto& m : t.missing) out << ' ' << m;
    out << ')';
  }
  out << '\n' << hf::analysis::period_fit_text(t.fit) << "period fit: " << (dir / "period_fit.json").string()
      << " and /period_fit in study_table.h5\n";
  if (t.rows == 0) {
    out << "no point has an analysis yet: no study figures\n";
    return problems;
  }
  echo();
  if (hf::run_child(figures) != 0) ++problems;
  return problems;
}

}  // namespace

int hf::app::study_main(int argc, char** argv) {
  std::string study_file;
  SchedulingOptions o;
  po::options_description opts(
      "hopperflow study STUDY.ini [options]: every series of the study (as hopperflow sweep runs each), then "
      "the study table, the period fit and the study figures");
  opts.add_options()("help,h", "show this help");
  add_scheduling_options(
      opts, o,
      {"local: the series one after the other here, each as hopperflow sweep runs it, then the study step; "
       "slurm: submit each series' job array and table job, and a study job after all the table jobs "
       "(afterany), print their job ids and return",
       "print every point's state, series by series (as hopperflow sweep --status), from its files; runs nothing",
       "the study step alone: how many points of each series finished, then study_table.csv/.h5, period_fit.json "
       "and the study figures from those with an analysis; runs no point; exit 1 when a point is not finished "
       "(the Slurm study job)"});
  po::variables_map vm;
  const char* footer = "Study file format: configs/sweeps/README.md (\"The whole study\"); what comes out: docs/STUDY.md";
  if (const int rc = parse_command_line(argc, argv, "study", opts, study_file, footer, vm); rc >= 0) return rc;
  auto refuse = [](const std::string& why) {
    std::cerr << "hopperflow study: " << why << '\n';
    return 2;
  };
  if (study_file.empty()) return refuse("give a study file, e.g. configs/sweeps/study.ini");
  if (const std::string why = scheduling_refusal(vm, o); !why.empty()) return refuse(why);
  hf::StudyPlan plan;
  try {
    plan = hf::read_study_plan(study_file);
  } catch (const std::exception& e) {
    return refuse(e.what());
  }

  if (o.status) {
    for (const auto& s : plan.series) {
      const auto points = every_point(s.plan);
      std::vector<hf::PointStatus> statuses;
      for (const auto* p : points) statuses.push_back(hf::point_status(*p));
      std::cout << "series " << s.name << " (" << s.file << "): sweep " << s.plan.key << " in " << s.plan.out_root
                << ":\n"
                << hf::status_table(s.plan, points, statuses) << '\n';
    }
    const bool table = fs::exists(fs::path(plan.out_root) / "study_table.csv");
    std::cout << "study step: " << (table ? "study_table.csv written" : "not taken yet") << " in " << plan.out_root << '\n';
    return 0;
  }
  if (o.table_only) return study_step(plan, study_file, o.dry_run, std::cout) ? 1 : 0;

  // Every point of every series before the first starts or is submitted.
  std::vector<std::vector<std::size_t>> to_run;
  for (const auto& s : plan.series) {
    try {
      to_run.push_back(points_to_run(s.plan, every_point(s.plan), run_sets(o), o.resume, false, o.dry_run, false));
    } catch (const std::exception& e) {
      std::cerr << "hopperflow study: series '" << s.name << "' (" << s.file << "): " << e.what()
                << "\nhopperflow study: nothing run\n";
      return 2;
    }
  }
  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string workdir = fs::current_path().string();

  if (o.scheduler == "slurm") {
    std::vector<std::string> table_jobs, submitted;
    try {
      for (std::size_t i = 0; i < plan.series.size(); ++i) {
        const auto& s = plan.series[i];
        std::cout << "series " << s.name << ":\n";
        const hf::SlurmSweep job{fs::absolute(s.file).lexically_normal().string(), self, workdir, to_run[i],
                                 o.extra_sets, false, ""};
        const hf::SlurmSubmission sub = submit_series(s.file, s.plan, job, o.slurm, o.dry_run, std::cout);
        for (const auto& id : {sub.array_job, sub.table_job})
          if (!id.empty()) submitted.push_back(id);
        table_jobs.push_back(o.dry_run ? "<table job of " + s.name + ">" : sub.table_job);
      }
      std::cout << "study:\n";
      const hf::SlurmStudy study{fs::absolute(study_file).lexically_normal().string(), self, workdir, table_jobs};
      const std::string id = hf::submit_slurm_study(plan.out_root, study, o.slurm, o.dry_run, std::cout);
      if (o.dry_run) return 0;
      std::cout << "study job " << id << ": after every series' table job (afterany), the study table, the period fit "
                << "and the study figures in " << fs::absolute(plan.out_root).string() << "/\n"
                << "follow with: hopperflow study " << study_file << " --status\n";
      return 0;
    } catch (const std::exception& e) {
      // Nothing left half-submitted: a study job would never come for these.
      for (const auto& id : submitted) hf::run_captured({"scancel", id});
      std::cerr << "hopperflow study: --scheduler slurm: " << e.what() << '\n';
      if (!submitted.empty()) {
        std::cerr << "hopperflow study: cancelled what was already submitted:";
        for (const auto& id : submitted) std::cerr << ' ' << id;
        std::cerr << '\n';
      }
      return 1;
    }
  }

  // Ctrl-C (or SIGTERM) reaches the running point, which checkpoints; then the study stops.
  hf::pass_stop_signals_to_children();
  const hf::PointRunOptions run_options{self, o.resume, false, o.dry_run};
  int problems = 0;
  for (const auto& s : plan.series) {
    std::cout << "== series " << s.name << " (" << s.file << ")" << std::endl;
    problems += run_series_here(s.name, s.plan, every_point(s.plan), o.extra_sets, run_options, std::cout);
    if (hf::stop_requested()) {
      std::cout << "stopped: the series after " << s.name << " and the study step were not taken; --resume continues\n";
      return 130;
    }
  }
  std::cout << "== study" << std::endl;
  problems += study_step(plan, study_file, o.dry_run, std::cout);
  return problems ? 1 : 0;
}
