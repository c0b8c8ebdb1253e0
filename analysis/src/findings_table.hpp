#pragma once
#include <string>

#include "analysis_result.hpp"

namespace hf::analysis {

// The short human-readable findings that `hopperflow analyze` prints on stdout at the end: the periods
// of velocity (speed) and coordination at the probe with their status, autocorrelation and noise
// band, the onset heights, the velocity-coordination lag, the COVs at the probe, the discharge rate,
// the body's solid fraction and coordination, and the periods stacked. Every number is a summary
// value of `result` (what summary.json holds), to 4 significant digits; "-" where summary.json has null.
std::string findings_table(const AnalysisResult& result);

}  // namespace hf::analysis
