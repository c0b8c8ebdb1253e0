#include <cmath>
#include <limits>

#include "core/log.hpp"
#include "measurements.hpp"
#include "time_series.hpp"

namespace hf::analysis {

void measure_discharge(const RunFile& run, const AnalysisSettings& settings, AnalysisResult& out) {
  const DischargeRecord d = run.discharge();
  const double total = run.total_grain_mass();
  std::vector<double> fraction(d.mass_passed.size());
  for (std::size_t i = 0; i < fraction.size(); ++i) fraction[i] = total > 0 ? d.mass_passed[i] / total : NAN;
  out.put("/discharge/time", d.time, {d.time.size()}, "time", "time after the opening");
  out.put("/discharge/mass_passed", d.mass_passed, {d.mass_passed.size()}, "mass", "mass passed through the outlet");
  out.put("/discharge/fraction_passed", fraction, {fraction.size()}, "1", "proportion of the material passed");
  const double end = std::isfinite(settings.discharge_fit_end) ? settings.discharge_fit_end
                                                               : (d.time.empty() ? 0 : d.time.back());
  std::vector<double> t, m;
  for (std::size_t i = 0; i < d.time.size(); ++i)
    if (d.time[i] >= settings.discharge_fit_start && d.time[i] <= end && fraction[i] < settings.discharge_fit_max_fraction) {
      t.push_back(d.time[i]);
      m.push_back(d.mass_passed[i]);
    }
  const LinearFit f = linear_fit(t, m);
  if (f.count < 3) log_warning("analysis: fewer than 3 discharge samples in the fit interval; discharge rate is NaN");
  out.summary["discharge_rate"] = f.count >= 3 ? f.slope : NAN;
  out.summary["discharge_intercept"] = f.count >= 3 ? f.intercept : NAN;
  out.summary["discharge_r2"] = f.count >= 3 ? f.r2 : NAN;
  out.summary["discharge_fit_start"] = t.empty() ? NAN : t.front();
  out.summary["discharge_fit_end"] = t.empty() ? NAN : t.back();
  out.summary["total_mass"] = total;
}

}  // namespace hf::analysis
