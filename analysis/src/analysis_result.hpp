#pragma once
#include <hdf5.h>

#include <map>
#include <string>
#include <vector>

namespace hf::analysis {

// One array of analysis.h5: row-major data of shape `dims`, with its units and meaning (written as
// attributes, and the source of docs/ANALYSIS.md's schema).
struct Dataset {
  std::vector<double> data;
  std::vector<hsize_t> dims;
  std::string units;
  std::string description;
  bool single_precision = false;  // large space-time maps are stored as float32
};

// Everything the analysis measured, keyed by the HDF5 path it is written to ("/axis/mean/speed").
struct AnalysisResult {
  std::map<std::string, Dataset> datasets;
  std::map<std::string, double> summary;            // the scalars of summary.json (and /summary attributes)
  std::map<std::string, std::string> summary_text;  // textual summary entries (e.g. wave directions)
  std::map<std::string, std::string> run_config;    // the run's /config attributes (provenance)
  std::map<std::string, std::string> settings;      // the analysis settings as used
  std::string run_path;

  void put(const std::string& path, std::vector<double> data, std::vector<hsize_t> dims, std::string units,
           std::string description, bool single_precision = false);
  const Dataset& at(const std::string& path) const;  // throws std::out_of_range naming the path
  const std::vector<double>& get(const std::string& path) const { return at(path).data; }
  double scalar(const std::string& key) const;       // summary value; throws naming the key
};

}  // namespace hf::analysis
