#include "analysis_output.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/version.hpp"
#include "hdf5_util.hpp"
#include "json_text.hpp"

namespace hf::analysis {
namespace {

// Creates the groups on the way to `path` and returns the parent group of its last component.
H5Id parent_group(hid_t file, const std::string& path, std::string& leaf) {
  const auto slash = path.find_last_of('/');
  leaf = path.substr(slash + 1);
  std::string partial;
  std::istringstream is(path.substr(0, slash));
  std::string part;
  while (std::getline(is, part, '/')) {
    if (part.empty()) continue;
    partial += "/" + part;
    if (!link_exists(file, partial)) create_group(file, partial);
  }
  return open_group(file, partial.empty() ? "/" : partial);
}

std::string json_object(const std::map<std::string, std::string>& m, const std::string& indent) {
  std::string out = "{";
  bool first = true;
  for (const auto& [k, v] : m) {
    out += (first ? "\n" : ",\n") + indent + "  " + json_string(k) + ": " + json_string(v);
    first = false;
  }
  return out + (first ? "}" : "\n" + indent + "}");
}

// The axial COV profiles of speed and coordination every ~0.1 D (the axis is sampled every 0.01 D,
// the fields are smoothed over 5 D): what a series' COV-profile figure draws. A study commits its
// points' summary.json, not their analysis.h5, so the figure can be drawn again in a later session.
constexpr double kProfileSpacing = 0.1;

std::string axis_cov_profiles_json(const AnalysisResult& r) {
  const char* const paths[] = {"/grid/axis/z", "/axis/cov/speed", "/axis/cov/coordination"};
  for (const char* p : paths)
    if (!r.datasets.count(p)) return "";
  const std::vector<double>& z = r.get(paths[0]);
  const std::size_t stride =
      z.size() < 2 ? 1 : std::max<std::size_t>(1, std::ceil(kProfileSpacing / (z[1] - z[0]) - 1e-9));
  std::string out = "  \"axis_cov_profiles\": {";
  const char* const names[] = {"z", "speed", "coordination"};
  for (int k = 0; k < 3; ++k) {
    out += std::string(k ? ",\n" : "\n") + "    " + json_string(names[k]) + ": [";
    const std::vector<double>& v = r.get(paths[k]);
    for (std::size_t i = 0; i < v.size(); i += stride) out += (i ? ", " : "") + json_number(v[i]);
    out += "]";
  }
  return out + "\n  },\n";
}

std::string run_version(const AnalysisResult& r) {
  auto it = r.run_config.find("version");
  return it == r.run_config.end() ? "" : it->second;
}

}  // namespace

void write_analysis_h5(const AnalysisResult& result, const std::string& path) {
  H5Id file = create_file(path);
  {
    H5Id cfg = create_group(file, "/config");
    for (const auto& [k, v] : result.run_config) write_string_attribute(cfg, k, v);
  }
  {
    H5Id prov = create_group(file, "/provenance");
    write_string_attribute(prov, "run_file", result.run_path);
    write_string_attribute(prov, "run_version", run_version(result));
    write_string_attribute(prov, "analysis_version", version());
  }
  {
    H5Id settings = create_group(file, "/settings");
    for (const auto& [k, v] : result.settings) write_string_attribute(settings, k, v);
  }
  for (const auto& [p, ds] : result.datasets) {
    std::string leaf;
    H5Id parent = parent_group(file, p, leaf);
    write_doubles(parent, leaf, ds.data, ds.dims, ds.single_precision);
    H5Id d(H5Dopen2(parent, leaf.c_str(), H5P_DEFAULT), H5Dclose, "reopening '" + p + "'");
    write_string_attribute(d, "units", ds.units);
    write_string_attribute(d, "description", ds.description);
  }
  {
    H5Id summary = link_exists(file, "/summary") ? open_group(file, "/summary") : create_group(file, "/summary");
    for (const auto& [k, v] : result.summary) write_double_attribute(summary, k, v);
    for (const auto& [k, v] : result.summary_text) write_string_attribute(summary, k, v);
  }
  H5Fflush(file, H5F_SCOPE_GLOBAL);
}

std::string summary_json(const AnalysisResult& result) {
  std::string out = "{\n";
  for (const auto& [k, v] : result.summary) out += "  " + json_string(k) + ": " + json_number(v) + ",\n";
  for (const auto& [k, v] : result.summary_text) out += "  " + json_string(k) + ": " + json_string(v) + ",\n";
  out += axis_cov_profiles_json(result);
  out += "  \"provenance\": {\n    \"run_file\": " + json_string(result.run_path) + ",\n    \"run_version\": " +
         json_string(run_version(result)) + ",\n    \"analysis_version\": " + json_string(version()) + "\n  },\n";
  out += "  \"config\": " + json_object(result.run_config, "  ") + ",\n";
  out += "  \"settings\": " + json_object(result.settings, "  ") + "\n}\n";
  return out;
}

void write_summary_json(const AnalysisResult& result, const std::string& path) {
  std::ofstream os(path);
  if (!os) throw FileError("cannot write '" + path + "'");
  os << summary_json(result);
  if (!os) throw FileError("error writing '" + path + "'");
}

}  // namespace hf::analysis
