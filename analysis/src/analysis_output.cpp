#include "analysis_output.hpp"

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
