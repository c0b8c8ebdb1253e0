#pragma once
// How run.h5 sums what the run appends (docs/ANALYSIS.md "Checksums in run.h5"), in one place for
// the writer (src/io) and the analysis that verifies it: a dataset's values, a row of a
// time-series group such as /eulerian, a discharge record.
#include <cstdint>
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

// A discharge record: its time, grains passed and mass passed.
inline std::uint64_t discharge_record_checksum(double time, double grains_passed, double mass_passed) {
  ContentChecksum sum;
  sum.add(time);
  sum.add(grains_passed);
  sum.add(mass_passed);
  return sum.value();
}

}  // namespace hf
