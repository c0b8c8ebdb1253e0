#pragma once
// What every `hopperflow bench ...` shares: the median it reports and its --threads list.
#include <string>
#include <vector>

namespace hf::bench {

double median(std::vector<double> v);

// "1,2" -> {1, 2}; throws std::invalid_argument naming the value and the accepted range [1, 256].
std::vector<int> parse_thread_counts(const std::string& text);

}  // namespace hf::bench
