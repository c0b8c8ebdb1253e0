#pragma once
#include <map>
#include <string>

#include "analysis_settings.hpp"

namespace hf::analysis {

// The settings that decide the sampled values (grid, MLS, solid-fraction kernel), as text: written
// into analysis.h5's /settings and onto the in-situ record, and compared between the two.
std::map<std::string, std::string> sampling_settings_record(const AnalysisSettings& settings);
std::string settings_text(double value);

}  // namespace hf::analysis
