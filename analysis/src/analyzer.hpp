#pragma once
#include <string>

#include "analysis_result.hpp"
#include "analysis_settings.hpp"

namespace hf::analysis {

// The whole analysis of one run.h5. Throws FileError (file not per contract) or std::invalid_argument
// (a setting out of range, naming it, its value and the accepted range).
AnalysisResult analyze_run(const std::string& run_path, const AnalysisSettings& settings);

}  // namespace hf::analysis
