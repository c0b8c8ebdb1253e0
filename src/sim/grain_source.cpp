#include "sim/grain_source.hpp"

#include <filesystem>

#include "io/grain_csv.hpp"
#include "sim/fill_state.hpp"

namespace hf {

namespace {
bool is_packing_file(const std::string& path) { return std::filesystem::path(path).extension() == ".h5"; }
}  // namespace

GrainSource read_grain_source(const std::string& path, double density) {
  GrainSource s;
  if (is_packing_file(path)) {
    FillState packing = read_packing(path, density);
    s.grains = std::move(packing.grains);
    for (auto& [k, v] : packing.info) s.info["packing." + k] = std::move(v);
    s.record.resize(s.grains.size());
    for (std::size_t k = 0; k < s.record.size(); ++k) s.record[k] = k + 1;
  } else {
    s.grains = read_grain_csv(path, density, &s.record);
  }
  return s;
}

}  // namespace hf
