#pragma once
// The layout of the in-situ record /eulerian (its contract: docs/ANALYSIS.md "In-situ record") in one place:
// what the run's sampler creates (in_situ_sampler.cpp) and read_eulerian_record expects. A row's
// fields are appended in the layout's order: surface, the axis quantities, the half-plane
// quantities.
#include "analysis_settings.hpp"
#include "eulerian_points.hpp"
#include "io/series_group.hpp"

namespace hf::analysis {

inline constexpr const char* kEulerianGroup = "/eulerian";

SeriesLayout eulerian_layout(const EulerianPoints& points, const AnalysisSettings& settings);

}  // namespace hf::analysis
