#include "eulerian_layout.hpp"

#include "core/version.hpp"
#include "sampling_settings.hpp"

namespace hf::analysis {

SeriesLayout eulerian_layout(const EulerianPoints& p, const AnalysisSettings& settings) {
  SeriesLayout l;
  l.group = kEulerianGroup;
  l.attributes = sampling_settings_record(settings);
  l.attributes["grid_spacing_used"] = settings_text(p.grid.spacing);
  l.attributes["precision"] = "float32";
  l.attributes["version"] = version();
  l.constants["axis_z"] = p.axis_z;
  l.constants["grid/r"] = p.grid.r;
  l.constants["grid/z"] = p.grid.z;
  l.constants["grid/ir"] = std::vector<double>(p.grid.ir.begin(), p.grid.ir.end());
  l.constants["grid/iz"] = std::vector<double>(p.grid.iz.begin(), p.grid.iz.end());
  l.constants["grid/theta"] = p.grid.theta;
  l.fields.push_back({"surface", {}});
  for (int q = 0; q < kAxisQuantities; ++q) l.fields.push_back({std::string("axis/") + kAxisNames[q], {p.n_z()}});
  for (int q = 0; q < kPlaneQuantities; ++q)
    l.fields.push_back({std::string("halfplane/") + kPlaneNames[q], {p.n_planes(), p.n_points()}});
  return l;
}

}  // namespace hf::analysis
