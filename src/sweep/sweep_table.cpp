#include "sweep/sweep_table.hpp"

#include <filesystem>
#include <ostream>

#include "sweep/child_process.hpp"
#include "sweep/sweep_status.hpp"

namespace hf {

namespace fs = std::filesystem;

int write_sweep_table(const SweepPlan& plan, const std::vector<const SweepPoint*>& points,
                      const SweepTableOptions& o, std::ostream& out) {
  std::vector<std::string> summaries;
  int problems = 0;
  if (o.dry_run) {
    for (const auto* p : points) summaries.push_back((fs::path(p->out_dir) / "summary.json").string());
  } else {
    std::vector<PointStatus> statuses;
    for (const auto* p : points) {
      statuses.push_back(point_status(*p, o.skip_analysis));
      if (statuses.back().state == PointState::Finished)
        summaries.push_back((fs::path(p->out_dir) / "summary.json").string());
      else
        ++problems;
    }
    out << "sweep " << plan.key << " in " << plan.out_root << ":\n" << status_table(plan, points, statuses) << std::flush;
  }
  if (o.skip_analysis || !o.figures || summaries.empty()) return problems;
  std::vector<std::string> args = {"/usr/bin/python3", std::string(HOPPERFLOW_SOURCE_DIR) + "/analysis/plots/sweep_figures.py"};
  args.insert(args.end(), summaries.begin(), summaries.end());
  args.insert(args.end(), {"--param", plan.key, "--out", (fs::path(plan.out_root) / "figures").string()});
  for (const auto& a : args) out << a << ' ';
  out << std::endl;
  if (!o.dry_run && run_child(args) != 0) ++problems;
  return problems;
}

}  // namespace hf
