#include "sweep/sweep_point.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>

#include "sweep/child_process.hpp"
#include "sweep/point_marker.hpp"
#include "sweep/sweep_status.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {
std::string command_line(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += a + ' ';
  return s;
}
}  // namespace

int run_sweep_point(const SweepPlan& plan, const SweepPoint& p, const std::vector<std::string>& common_sets,
                    const PointRunOptions& o, std::ostream& echo) {
  const std::string name = "point " + plan.key + " = " + p.value;
  const fs::path dir(p.out_dir), run_h5 = dir / "run.h5", summary = dir / "summary.json";
  std::vector<std::string> run = {o.self, "run", plan.base_config, "--out", p.out_dir};
  for (const auto& s : point_assignments(p, common_sets)) run.insert(run.end(), {"--set", s});
  std::vector<std::string> analyze = {o.self, "analyze", run_h5.string(), "--out", (dir / "analysis.h5").string(),
                                      "--summary", summary.string()};
  analyze.insert(analyze.end(), plan.analyze_args.begin(), plan.analyze_args.end());
  if (o.dry_run) {
    echo << command_line(run) << '\n';
    if (!o.skip_analysis) echo << command_line(analyze) << '\n';
    return 0;
  }

  fs::create_directories(dir);
  const auto lock = PointLock::take(p.out_dir);
  if (!lock) {
    echo << "hopperflow sweep: " << name << " is being run by another runner (" << point_lock_path(p.out_dir)
         << " is locked; see --status); not started" << std::endl;
    return kPointBusy;
  }
  if (o.resume && point_finished(p, o.skip_analysis)) {
    echo << name << ": finished, skipped" << std::endl;
    return 0;
  }
  auto ended = [&](const std::string& step, int rc) {
    const bool stopped = rc == 130 || stop_requested();
    write_point_marker(p.out_dir, PointMarker::now(stopped ? "interrupted" : "failed", step, rc));
    echo << "hopperflow sweep: " << name << ": " << step << (stopped ? " stopped" : " failed") << " (exit " << rc
         << ")" << std::endl;
    return rc == 0 ? 130 : rc;
  };
  // A run that ended well before (its analysis was cut off, or not asked for) is not run again.
  const auto before = read_point_marker(p.out_dir);
  const bool run_done = o.resume && before && (before->step == "analyze" || (before->state == "finished" && before->step == "run"));
  if (!run_done) {
    if (stop_requested()) return ended("run", 130);  // stopped before it began: nothing to start
    if (o.resume && fs::exists(run_h5)) run.push_back("--resume");
    write_point_marker(p.out_dir, PointMarker::now("running", "run"));
    echo << command_line(run) << std::endl;
    if (const int rc = run_child(run); rc != 0) return ended("run", rc);
  }
  if (o.skip_analysis) {
    write_point_marker(p.out_dir, PointMarker::now("finished", "run"));
    return 0;
  }
  if (stop_requested()) return ended("analyze", 130);
  write_point_marker(p.out_dir, PointMarker::now("running", "analyze"));
  const std::string log = (dir / "analyze.log").string();
  std::ofstream(log, std::ios::app) << "---- " << command_line(analyze) << '\n';
  echo << command_line(analyze) << "(output in " << log << ")" << std::endl;
  if (const int rc = run_child(analyze, log); rc != 0) return ended("analyze", rc);
  write_point_marker(p.out_dir, PointMarker::now("finished", "analyze"));
  return 0;
}

}  // namespace hf
