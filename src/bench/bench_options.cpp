#include "bench/bench_options.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace hf::bench {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::vector<int> parse_thread_counts(const std::string& text) {
  constexpr int kMaxThreads = 256;
  std::vector<int> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    std::size_t used = 0;
    int t = 0;
    try {
      t = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || t < 1 || t > kMaxThreads)
      throw std::invalid_argument("--threads = '" + text + "': '" + item + "' is not a count in [1, " +
                                  std::to_string(kMaxThreads) + "]; e.g. 1,2");
    out.push_back(t);
  }
  if (out.empty()) throw std::invalid_argument("--threads = '" + text + "': empty; e.g. 1,2");
  return out;
}

}  // namespace hf::bench
