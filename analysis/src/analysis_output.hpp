#pragma once
#include <string>

#include "analysis_result.hpp"

namespace hf::analysis {

// analysis.h5: every dataset of the result at its path (attributes `units`, `description`), the run's
// /config attributes copied to /config, /provenance (run file, run version, analysis version),
// /settings (the options used) and /summary (the scalars as attributes). Schema: docs/ANALYSIS.md.
void write_analysis_h5(const AnalysisResult& result, const std::string& path);

// summary.json: the scalars (NaN as null), the textual entries, and provenance: run file, run
// version, analysis version, the run's config and the analysis settings.
void write_summary_json(const AnalysisResult& result, const std::string& path);
std::string summary_json(const AnalysisResult& result);

}  // namespace hf::analysis
