#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace hf {

// sample.source other than 'generate': a grain CSV (io/grain_csv.hpp), or a packing file
// (*.h5, the layout of fill.h5: sim/fill_state.hpp), e.g. the settled reference packing the
// demo starts from. `record` names each grain's line (CSV) or row + 1 (packing), by id, for
// messages; `info` gets the packing's attributes (how it was made) for the run's provenance.
struct GrainSource {
  Particles grains;
  std::vector<std::size_t> record;
  std::map<std::string, std::string> info;
};

GrainSource read_grain_source(const std::string& path, double density);

}  // namespace hf
