// `hopperflow analyze RUN.h5`: the instationarity diagnostics of one run (analysis.h5, summary.json).
#include <unistd.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "analysis_output.hpp"
#include "analyzer.hpp"
#include "findings_table.hpp"
#include "app/commands.hpp"
#include "hdf5_util.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using hf::analysis::AnalysisSettings;

namespace {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char b[32];
  if (s >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(b, sizeof b, "%lds", s);
  return b;
}

// Progress on stderr: frames done/total, rate, ETA; at most once a second (and at the end).
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO)), start_(clock::now()), last_(start_) {}
  void operator()(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    const auto now = clock::now();
    if (done < total && now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? done / elapsed : 0;
    std::fprintf(stderr, "%sanalyze: frame %zu/%zu (%.0f%%), %.2f frames/s, elapsed %s, ETA %s%s", tty_ ? "\r" : "",
                 done, total, 100.0 * done / total, rate, duration_text(elapsed).c_str(),
                 duration_text(rate > 0 ? (total - done) / rate : NAN).c_str(), tty_ && done < total ? "   " : "\n");
    std::fflush(stderr);
  }

 private:
  using clock = std::chrono::steady_clock;
  bool enabled_, tty_;
  clock::time_point start_, last_;
};

// Writes through a temporary file renamed into place, so an interrupted or failed write leaves no
// half-written output and never replaces an earlier one.
template <class Write>
void write_atomically(const fs::path& target, Write&& write) {
  const fs::path tmp = target.string() + ".tmp-" + std::to_string(getpid());
  try {
    write(tmp.string());
    fs::rename(tmp, target);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace

int hf::app::analyze_main(int argc, char** argv) {
  AnalysisSettings s;
  std::string run_path, out_path, summary_path;
  bool force = false, quiet = false;
  double window_start = NAN, window_end = NAN, probe_below = NAN, probe_r = NAN, fit_end = NAN, max_lag = NAN;

  po::options_description opts(
      "usage: hopperflow analyze RUN.h5 [options]\n\n"
      "Turns a run's run.h5 into the study's instationarity diagnostics: Eulerian fields on 8 half-planes\n"
      "and on the axis (moving least squares, Gaussian solid fraction), mean/std maps, space-time diagrams,\n"
      "autocorrelation and periods, stacking, velocity-coordination lag, wave propagation, discharge rate.\n"
      "Writes analysis.h5 (schema: docs/ANALYSIS.md) and summary.json. Lengths in D, times in time units.\n\noptions");
  // clang-format off
  opts.add_options()
    ("help,h", "show this help")
    ("out,o", po::value(&out_path), "analysis file to write (default: analysis.h5 beside RUN.h5)")
    ("summary", po::value(&summary_path), "summary JSON to write (default: summary.json beside --out)")
    ("force", po::bool_switch(&force), "overwrite existing outputs (default: refuse)")
    ("window-start", po::value(&window_start), "start of the observation window (default: /config output.window_start)")
    ("window-end", po::value(&window_end), "end of the observation window (default: /config output.window_end)")
    ("probe-z", po::value(&s.probe_z)->default_value(s.probe_z), "probe height on the axis (D)")
    ("probe-below-surface", po::value(&probe_below), "put the probe this far (D) below the mean free surface instead of --probe-z")
    ("probe-r", po::value(&probe_r), "radius (D) of the off-axis stacking point at the probe height (default: half the wall radius)")
    ("mls-radius", po::value(&s.sampler.mls.radius)->default_value(s.sampler.mls.radius), "moving least squares support radius (D)")
    ("mls-min-neighbours", po::value(&s.sampler.mls.min_neighbours)->default_value(s.sampler.mls.min_neighbours),
       "fewer grains in the MLS support: the point is missing (NaN)")
    ("mls-max-offset", po::value(&s.sampler.mls.max_offset)->default_value(s.sampler.mls.max_offset),
       "weighted centroid of the support farther than this fraction of the radius: missing (one-sided support)")
    ("sf-cutoff", po::value(&s.sampler.sf_cutoff)->default_value(s.sampler.sf_cutoff), "solid-fraction kernel cut-off (D)")
    ("sf-sigma", po::value(&s.sampler.sf_sigma)->default_value(s.sampler.sf_sigma), "solid-fraction Gaussian width (D)")
    ("half-planes", po::value(&s.half_planes)->default_value(s.half_planes), "number of vertical half-planes, equally spaced in azimuth")
    ("grid-spacing", po::value(&s.grid_spacing)->default_value(s.grid_spacing), "half-plane grid spacing (D); 0: chosen for --grid-points")
    ("grid-points", po::value(&s.grid_points)->default_value(s.grid_points), "wanted points per half-plane when --grid-spacing is 0")
    ("axis-spacing", po::value(&s.axis_spacing)->default_value(s.axis_spacing), "axis sampling interval (D)")
    ("max-lag", po::value(&max_lag), "longest autocorrelation lag (time units; default: half the window, "
       "the most it may be: only narrows the search)")
    ("periodic-threshold", po::value(&s.periodic_threshold)->default_value(s.periodic_threshold),
       "A(T, z) at or above this and above its 95% noise band: periodic (status, onset heights); also the "
       "stacking-coherence threshold")
    ("stack-periods", po::value(&s.stack_periods)->default_value(s.stack_periods), "periods stacked")
    ("stack-bins", po::value(&s.stack_bins)->default_value(s.stack_bins), "phase bins per stacked period; 0: T/dt")
    ("discharge-fit-start", po::value(&s.discharge_fit_start)->default_value(s.discharge_fit_start),
       "discharge-rate fit from this time (time units after the opening)")
    ("discharge-fit-end", po::value(&fit_end), "discharge-rate fit up to this time (default: end of the record)")
    ("discharge-fit-max-fraction", po::value(&s.discharge_fit_max_fraction)->default_value(s.discharge_fit_max_fraction),
       "fit only while less than this fraction of the material has passed")
    ("body-margin", po::value(&s.body_margin)->default_value(s.body_margin),
       "hopper body for the body means: this far (D) from wall, outlet and free surface")
    ("threads", po::value(&s.threads)->default_value(s.threads), "OpenMP threads (0: OpenMP default)")
    ("source", po::value(&s.source)->default_value(s.source),
       "where the Eulerian fields come from: eulerian (the run's in-situ record /eulerian, output.eulerian = on), "
       "frames (sampled from the frames in the window), auto (the record when the run has one)")
    ("quiet,q", po::bool_switch(&quiet), "no progress on stderr (the findings still go to stdout)");
  // clang-format on
  po::options_description hidden;
  hidden.add_options()("run", po::value(&run_path));
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("run", 1);

  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    if (vm.count("help")) {
      std::cout << opts << '\n';
      return 0;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "hopperflow analyze: " << e.what() << "\n(see hopperflow analyze --help)\n";
    return 2;
  }
  if (run_path.empty()) {
    std::cerr << "hopperflow analyze: missing RUN.h5 (see hopperflow analyze --help)\n";
    return 2;
  }
  s.window_start = window_start;
  s.window_end = window_end;
  s.probe_below_surface = probe_below;
  s.probe_r = probe_r;
  s.discharge_fit_end = fit_end;
  s.max_lag = max_lag;

  const fs::path run(run_path);
  const fs::path out = out_path.empty() ? run.parent_path() / "analysis.h5" : fs::path(out_path);
  const fs::path summary = summary_path.empty() ? out.parent_path() / "summary.json" : fs::path(summary_path);
  if (!fs::exists(run)) {
    std::cerr << "hopperflow analyze: RUN.h5 '" << run_path << "' does not exist\n";
    return 2;
  }
  for (const fs::path& p : {out, summary}) {
    if (fs::exists(p) && !force) {
      std::cerr << "hopperflow analyze: '" << p.string() << "' exists; not overwriting it (use --force)\n";
      return 2;
    }
    const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    if (!fs::is_directory(dir)) {
      std::cerr << "hopperflow analyze: directory '" << dir.string() << "' for '" << p.string() << "' does not exist\n";
      return 2;
    }
  }
  if (fs::absolute(out) == fs::absolute(summary) || fs::absolute(out) == fs::absolute(run)) {
    std::cerr << "hopperflow analyze: --out, --summary and RUN.h5 must be three different files\n";
    return 2;
  }

  Progress progress(!quiet);
  s.progress = [&](std::size_t done, std::size_t total) { progress(done, total); };
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const hf::analysis::AnalysisResult result = hf::analysis::analyze_run(run_path, s);
    write_atomically(out, [&](const std::string& p) { hf::analysis::write_analysis_h5(result, p); });
    write_atomically(summary, [&](const std::string& p) { hf::analysis::write_summary_json(result, p); });
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet)
      std::fprintf(stderr, "analyze: %s and %s written in %s\n", out.string().c_str(), summary.string().c_str(),
                   duration_text(secs).c_str());
    // The findings are the command's result, not progress: on stdout, with or without --quiet.
    std::cout << hf::analysis::findings_table(result) << std::flush;
  } catch (const std::invalid_argument& e) {
    std::cerr << "\nhopperflow analyze: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "\nhopperflow analyze: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
