#include "analysis_result.hpp"

#include <stdexcept>

namespace hf::analysis {

void AnalysisResult::put(const std::string& path, std::vector<double> data, std::vector<hsize_t> dims,
                         std::string units, std::string description, bool single_precision) {
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  if (total != data.size()) throw std::logic_error("analysis result '" + path + "': shape does not match data");
  datasets[path] = Dataset{std::move(data), std::move(dims), std::move(units), std::move(description), single_precision};
}

const Dataset& AnalysisResult::at(const std::string& path) const {
  auto it = datasets.find(path);
  if (it == datasets.end()) throw std::out_of_range("analysis result has no dataset '" + path + "'");
  return it->second;
}

double AnalysisResult::scalar(const std::string& key) const {
  auto it = summary.find(key);
  if (it == summary.end()) throw std::out_of_range("analysis summary has no entry '" + key + "'");
  return it->second;
}

}  // namespace hf::analysis
