#include "findings_table.hpp"

#include <cmath>
#include <cstdio>

namespace hf::analysis {
namespace {

// A summary value to 4 significant digits, "-" where summary.json writes null (NaN or absent).
std::string value(const AnalysisResult& r, const std::string& key) {
  const auto it = r.summary.find(key);
  if (it == r.summary.end() || !std::isfinite(it->second)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", it->second);
  return b;
}

std::string text(const AnalysisResult& r, const std::string& key) {
  const auto it = r.summary_text.find(key);
  return it == r.summary_text.end() ? "-" : it->second;
}

std::string row(const char* a, const std::string& b, const std::string& c, const std::string& d, const std::string& e,
                const std::string& f, const std::string& g) {
  char line[256];
  std::snprintf(line, sizeof line, "  %-13s %-16s %-9s %-9s %-9s %-9s %s\n", a, b.c_str(), c.c_str(), d.c_str(), e.c_str(),
                f.c_str(), g.c_str());
  return line;
}

}  // namespace

std::string findings_table(const AnalysisResult& r) {
  std::string out = "findings at the probe z = " + value(r, "probe_z") + " D (window " + value(r, "window_start") + " to " +
                    value(r, "window_end") + ", lags searched up to " + value(r, "max_lag") + "; the numbers of summary.json)\n";
  out += row("quantity", "status", "period", "peak lag", "A(peak)", "band", "onset z");
  for (const char* q : {"velocity", "coordination"}) {
    const std::string k = q;
    out += row(q, text(r, "period_" + k + "_status"), value(r, "period_" + k), value(r, "peak_lag_" + k),
               value(r, "max_autocorrelation_" + k), value(r, "band_" + k), value(r, "onset_z_" + k));
  }
  out += "  lag           " + text(r, "lag_velocity_coordination_text") + " (" + value(r, "lag_velocity_coordination") + " T)\n";
  out += "  COV           velocity " + value(r, "velocity_cov") + ", coordination " + value(r, "coordination_cov") + "\n";
  out += "  discharge     " + value(r, "discharge_rate") + " mass per time unit (R^2 " + value(r, "discharge_r2") + ")\n";
  out += "  body          solid fraction " + value(r, "solid_fraction_body_mean") + ", coordination " +
         value(r, "coordination_body_mean") + "\n";
  out += "  stacking      " + value(r, "stack_periods") + " periods stacked of " + value(r, "stack_periods_requested") +
         " asked; " + value(r, "periods_in_window") + " periods in the window\n";
  return out;
}

}  // namespace hf::analysis
