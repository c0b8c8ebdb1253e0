#pragma once
// How run.h5 sums what the run appends (docs/ANALYSIS.md "Checksums in run.h5"), in one place for
// the writer (src/io) and the analysis that verifies it: a dataset's values, a row of a
// time-series group such as /eulerian, a discharge record.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/content_checksum.hpp"

namespace hf {

// A dataset's values (a frame's, /grains/diameter): their count, then each as float64.
template <class T>
std::uint64_t values_checksum(const T* values, std::size_t n) {
  ContentChecksum sum;
  sum.add_as_doubles(values, n);
  return sum.value();
}

// A row of a time-series group: its time, then each field's row (first value, count) in the
// order of the group's series_fields.
template <class T>
std::uint64_t series_row_checksum(double time, const std::vector<std::pair<const T*, std::size_t>>& fields) {
  ContentChecksum sum;
  sum.add(time);
  for (const auto& [row, count] : fields) sum.add_as_doubles(row, count);
  return sum.value();
}

// The string attributes of a group (/config, /eulerian), (name, value) in name order; not the
// attribute `checksum` that holds the sum.
inline std::uint64_t attributes_checksum(const std::map<std::string, std::string>& attributes) {
  ContentChecksum sum;
  sum.add(attributes);
  return sum.value();
}

// What readers of run.h5 say when `what` (file and object, e.g. "run.h5: /config") does not match
// its checksum; `parts` is what was summed ("values", "attributes").
inline std::string damaged_message(const std::string& what, const std::string& parts, std::uint64_t sum) {
  return what + " is damaged: its " + parts + " sum to " + checksum_hex(sum) + ", not to the checksum they were written with";
}

// A discharge record: its time, grains passed and mass passed.
inline std::uint64_t discharge_record_checksum(double time, double grains_passed, double mass_passed) {
  ContentChecksum sum;
  sum.add(time);
  sum.add(grains_passed);
  sum.add(mass_passed);
  return sum.value();
}

}  // namespace hf
