#include "eulerian_record.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/printable_text.hpp"
#include "io/run_file_checksums.hpp"

#include "eulerian_layout.hpp"
#include "sampling_settings.hpp"

namespace hf::analysis {
namespace {

// Command-line names of the sampling settings, for messages.
const std::map<std::string, std::string> kOptionOf = {
    {"mls_radius", "--mls-radius"},     {"mls_min_neighbours", "--mls-min-neighbours"},
    {"mls_max_offset", "--mls-max-offset"}, {"mls_min_rcond", "MLS reciprocal condition"},
    {"sf_cutoff", "--sf-cutoff"},       {"sf_sigma", "--sf-sigma"},
    {"cell_size", "cell size"},         {"half_planes", "--half-planes"},
    {"grid_spacing", "--grid-spacing"}, {"grid_points", "--grid-points"},
    {"axis_spacing", "--axis-spacing"}};

}  // namespace

bool has_eulerian_record(const RunFile& run) { return link_exists(run.handle(), std::string(kEulerianGroup) + "/time"); }

EulerianSeries read_eulerian_record(const RunFile& run, const HopperGeometry& hopper, double start, double end,
                                    const AnalysisSettings& settings) {
  const std::string g = kEulerianGroup;
  H5Id group = open_linked_group(run.handle(), g, run.path() + ": " + g);
  const auto recorded = read_verified_attributes(group, run.path() + ": " + g);
  for (const auto& [key, wanted] : sampling_settings_record(settings)) {
    auto it = recorded.find(key);
    if (it == recorded.end()) throw FileError(run.path() + ": " + g + " lacks the attribute '" + key + "'");
    if (it->second != wanted)
      throw std::invalid_argument(kOptionOf.at(key) + " = " + wanted + ": the run's in-situ record " + g +
                                  " was sampled with " + printable(it->second) + "; accepted: " + printable(it->second) +
                                  ", or --source frames on a run with frames in the window");
  }
  const std::vector<double> time = read_doubles(group, "time");
  std::size_t rows = time.size();
  std::vector<std::vector<double>> axis(kAxisQuantities), plane(kPlaneQuantities);
  const std::vector<double> surface = read_doubles(group, "surface");
  rows = std::min(rows, surface.size());
  for (int q = 0; q < kAxisQuantities; ++q) {
    axis[q] = read_doubles(group, std::string("axis/") + kAxisNames[q]);
  }
  for (int q = 0; q < kPlaneQuantities; ++q) plane[q] = read_doubles(group, std::string("halfplane/") + kPlaneNames[q]);

  const std::vector<double> axis_z = read_doubles(group, "axis_z");
  // Checked before the points are rebuilt from it: damaged bits would size the rebuilt axis.
  if (axis_z.empty() || !possible_axis_end(axis_z.back(), hopper, settings))
    throw FileError(run.path() + ": " + g + "/axis_z is damaged: " +
                    (axis_z.empty() ? std::string("it holds no point")
                                    : "its last point z = " + settings_text(axis_z.back()) +
                                          " D is not on the hopper's axis [0, " + settings_text(hopper.height) + "] D"));
  const EulerianPoints points(hopper, settings, axis_z.back());
  if (points.axis_z != axis_z || points.grid.r != read_doubles(group, "grid/r"))
    throw FileError(run.path() + ": " + g + ": its grid is not the one its settings and the hopper give");
  const std::size_t n_z = points.n_z(), per = points.n_planes() * points.n_points();
  // A kill can leave the fields a row longer than time (written last); cut to the shortest.
  for (const auto& a : axis) rows = std::min(rows, a.size() / std::max<std::size_t>(n_z, 1));
  for (const auto& p : plane) rows = std::min(rows, p.size() / std::max<std::size_t>(per, 1));
  const bool summed = link_exists(group, "checksum");  // not in a record written before rows had one
  const std::vector<std::uint64_t> written = summed ? read_uint64(group, "checksum") : std::vector<std::uint64_t>{};
  if (summed) rows = std::min(rows, written.size());

  std::size_t r0 = 0;
  while (r0 < rows && time[r0] < start - 1e-9) ++r0;
  std::size_t r1 = r0;
  while (r1 < rows && time[r1] <= end + 1e-9) ++r1;

  // Each row's checksum (io/series_group.hpp), over its time and the fields in the order of
  // series_fields.
  if (summed) {
    std::vector<std::pair<const double*, std::size_t>> fields;  // [row 0 of the field, values per row]
    std::istringstream names(recorded.count("series_fields") ? recorded.at("series_fields") : "");
    for (std::string name; std::getline(names, name, ',');) {
      const std::size_t before = fields.size();
      if (name == "surface") fields.push_back({surface.data(), 1});
      for (int q = 0; q < kAxisQuantities; ++q)
        if (name == std::string("axis/") + kAxisNames[q]) fields.push_back({axis[q].data(), n_z});
      for (int q = 0; q < kPlaneQuantities; ++q)
        if (name == std::string("halfplane/") + kPlaneNames[q]) fields.push_back({plane[q].data(), per});
      if (fields.size() == before)
        throw FileError(run.path() + ": " + g + ": series_fields names '" + name + "', not a field of the record");
    }
    std::vector<std::pair<const double*, std::size_t>> row;
    for (std::size_t t = r0; t < r1; ++t) {
      row.clear();
      for (const auto& [row0, count] : fields) row.push_back({row0 + t * count, count});
      const std::uint64_t sum = series_row_checksum(time[t], row);
      if (sum != written[t])
        throw FileError(damaged_message(run.path() + ": " + g + ": the row at t = " + std::to_string(time[t]), "values", sum));
    }
  }
  EulerianSeries s;
  s.start(points, r1 - r0);
  for (std::size_t t = r0; t < r1; ++t) {
    const std::size_t k = t - r0;
    s.time[k] = time[t];
    s.surface[k] = surface[t];
    for (int q = 0; q < kAxisQuantities; ++q)
      std::copy_n(axis[q].begin() + t * n_z, n_z, s.axis[q].begin() + k * n_z);
    for (int q = 0; q < kPlaneQuantities; ++q)
      std::copy_n(plane[q].begin() + t * per, per, s.plane[q].begin() + k * per);
  }
  return s;
}

}  // namespace hf::analysis
