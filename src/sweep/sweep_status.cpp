#include "sweep/sweep_status.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sweep/point_marker.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {
fs::path in(const SweepPoint& p, const char* name) { return fs::path(p.out_dir) / name; }

// The last non-empty line of a text file that starts with `prefix` ("" when none).
std::string last_line(const fs::path& file, const std::string& prefix = "") {
  std::ifstream f(file);
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty() && line.rfind(prefix, 0) == 0) last = line;
  return last;
}

std::string age_of(const fs::path& file) {
  std::error_code ec;
  const auto t = fs::last_write_time(file, ec);
  if (ec) return "";
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(fs::file_time_type::clock::now() - t).count();
  return " (run.log written " + std::to_string(std::max<long long>(0, s)) + " s ago)";
}

std::string where(const PointMarker& m) {
  std::string s = "host " + m.host + ", pid " + std::to_string(m.pid);
  if (m.job.in_slurm()) s += ", " + m.job.text();
  return s;
}

std::string log_of(const std::string& step) { return step == "analyze" ? "analyze.log" : "run.log"; }

PointStatus last_words(PointState state, const SweepPoint& p, const std::string& what, const std::string& step) {
  const std::string line = last_line(in(p, log_of(step).c_str()));
  return {state, what + (line.empty() ? "" : "; last line of " + log_of(step) + ": " + line)};
}
}  // namespace

const char* state_name(PointState s) {
  switch (s) {
    case PointState::NotStarted: return "not started";
    case PointState::Running: return "running";
    case PointState::Interrupted: return "interrupted";
    case PointState::Failed: return "failed";
    case PointState::Finished: return "finished";
  }
  return "?";
}

bool point_finished(const SweepPoint& p, bool skip_analysis) {
  if (fs::exists(in(p, "summary.json"))) return true;
  if (!skip_analysis) return false;
  const auto m = read_point_marker(p.out_dir);
  return m && m->state == "finished";
}

PointStatus point_status(const SweepPoint& p, bool skip_analysis) {
  const auto m = read_point_marker(p.out_dir);
  if (point_lock_held(p.out_dir)) {
    std::string d = m && m->step == "analyze" ? "analyze" : last_line(in(p, "run.log"), "progress: ");
    if (d.empty()) d = "starting";
    if (d != "analyze" && d != "starting") d += age_of(in(p, "run.log"));
    if (m) d += "; " + where(*m);
    return {PointState::Running, d};
  }
  if (fs::exists(in(p, "summary.json"))) return {PointState::Finished, "summary.json"};
  if (skip_analysis && m && m->state == "finished") return {PointState::Finished, "run finished (no analysis)"};
  const bool checkpoint = fs::exists(in(p, "run.checkpoint.h5")), run_file = fs::exists(in(p, "run.h5"));
  if (m) {
    const std::string step = m->step, code = std::to_string(m->exit_code);
    if (m->state == "failed") return last_words(PointState::Failed, p, step + " exited " + code, step);
    if (m->state == "interrupted") {
      // Where the run stopped: its own word, else its last progress line.
      std::string at = last_line(in(p, "run.log"), "warning: interrupted");
      if (at.empty()) at = last_line(in(p, "run.log"), "progress: ");
      return {PointState::Interrupted, step + " stopped by a signal (exit " + code + ") at " + m->time +
                                           (step == "run" && !at.empty() ? ", " + at : "") +
                                           "; resubmitting with --resume continues it"};
    }
    if (m->state == "running") {
      const std::string killed = "killed during its " + step + " (no exit recorded; " + where(*m) + ")";
      if (step == "analyze" || checkpoint || !run_file)
        return last_words(PointState::Interrupted, p,
                          killed + "; resubmitting with --resume continues it" +
                              (step == "run" && checkpoint ? " from run.checkpoint.h5" : ""),
                          step);
      return last_words(PointState::Failed, p,
                        killed + " before its first checkpoint; remove run.h5 and run.xdmf to start it over", step);
    }
    if (m->state == "finished" && step == "run")
      return {PointState::Interrupted, "run finished without its analysis (--no-analysis); resubmitting with --resume "
                                       "runs the analysis"};
    if (m->state == "finished") return {PointState::Failed, "point.state says finished, but summary.json is missing"};
  }
  if (checkpoint)
    return last_words(PointState::Interrupted, p, "run.checkpoint.h5 without point.state (a run started by hand?)", "run");
  if (run_file || fs::exists(in(p, "run.log")))
    return last_words(PointState::Failed, p, "no summary.json, no checkpoint and no point.state", "run");
  return {PointState::NotStarted, ""};
}

std::string status_table(const SweepPlan& plan, const std::vector<const SweepPoint*>& points,
                         const std::vector<PointStatus>& statuses) {
  std::ostringstream os;
  std::size_t width = 0;
  for (const auto* p : points) width = std::max(width, p->value.size());
  std::map<PointState, int> count;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string v = points[k]->value, state = state_name(statuses[k].state);
    std::string line = plan.key + " = " + v + std::string(width - v.size(), ' ') + "  " + state +
                       std::string(12 - state.size(), ' ') + statuses[k].detail;
    line.erase(line.find_last_not_of(' ') + 1);
    os << line << '\n';
    ++count[statuses[k].state];
  }
  os << points.size() << " point" << (points.size() == 1 ? "" : "s") << ":";
  bool first = true;
  for (const auto& [state, n] : count) {
    os << (first ? " " : ", ") << n << ' ' << state_name(state);
    first = false;
  }
  os << '\n';
  return os.str();
}

}  // namespace hf
