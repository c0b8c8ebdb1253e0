#include "sampling_settings.hpp"

#include <sstream>

namespace hf::analysis {

std::string settings_text(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

std::map<std::string, std::string> sampling_settings_record(const AnalysisSettings& s) {
  return {{"mls_radius", settings_text(s.sampler.mls.radius)},
          {"mls_min_neighbours", settings_text(s.sampler.mls.min_neighbours)},
          {"mls_max_offset", settings_text(s.sampler.mls.max_offset)},
          {"mls_min_rcond", settings_text(s.sampler.mls.min_rcond)},
          {"sf_cutoff", settings_text(s.sampler.sf_cutoff)},
          {"sf_sigma", settings_text(s.sampler.sf_sigma)},
          {"cell_size", settings_text(s.sampler.cell_size)},
          {"half_planes", settings_text(s.half_planes)},
          {"grid_spacing", settings_text(s.grid_spacing)},
          {"grid_points", settings_text(s.grid_points)},
          {"axis_spacing", settings_text(s.axis_spacing)}};
}

}  // namespace hf::analysis
