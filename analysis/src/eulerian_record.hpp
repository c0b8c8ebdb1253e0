#pragma once
#include "analysis_settings.hpp"
#include "eulerian_pass.hpp"
#include "hopper_geometry.hpp"
#include "run_file.hpp"

namespace hf::analysis {

// The run's in-situ Eulerian record (/eulerian, eulerian_layout.hpp), if it has one.
bool has_eulerian_record(const RunFile& run);

// Its samples with time in [start, end] (1e-9 tolerance), as the frame pass would give them.
// Throws std::invalid_argument naming the option when `settings` asks for a sampling (grid, MLS,
// kernel) other than the record's, and FileError when the record is damaged or empty.
EulerianSeries read_eulerian_record(const RunFile& run, const HopperGeometry& hopper, double start, double end,
                                    const AnalysisSettings& settings);

}  // namespace hf::analysis
