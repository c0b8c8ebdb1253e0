#pragma once
// The in-situ Eulerian record (output.eulerian = on): at every output.interval in the window, the
// run samples the analysis grid as `hopperflow analyze` would sample its frames, through the same
// code (eulerian_points.hpp, default analysis settings), and appends one row to /eulerian of
// run.h5 (eulerian_layout.hpp).
// The grains are given to the sampler as a frame of output.precision in id order would give them
// to `hopperflow analyze`, so both paths sample the same numbers and record the same bits.
#include <memory>

#include "analysis_settings.hpp"
#include "sim/run_driver.hpp"

namespace hf::analysis {

// The settings the in-situ record samples with (the analysis defaults).
AnalysisSettings in_situ_settings();

// For RunRequest::observers: the sampler when output.eulerian = on, else null.
std::unique_ptr<DischargeObserver> make_in_situ_sampler(const ObserverContext& context);

}  // namespace hf::analysis
