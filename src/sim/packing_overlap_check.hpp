#pragma once
#include <cstddef>
#include <vector>

#include "core/config.hpp"
#include "core/particles.hpp"

namespace hf {

// A start packing read from sample.source (a grain CSV or a packing file), checked by
// check_run_inputs before any work: no two grains may overlap by more than
// watchdog.max_overlap_fraction of the smaller radius, nor share a centre. Such a packing is not a state the contact
// law can start from (coincident centres give it no normal at all); the watchdog would stop the
// run at its first check, so it is refused here, as bad input, with the two grains' records.
// Throws ConfigError naming sample.source, the two records (CSV line or packing row, from
// `record` by slot), their positions and overlap, how many pairs are beyond, and the bound.
void check_grains_apart(const Config& config, const Particles& grains, const std::vector<std::size_t>& record);

}  // namespace hf
