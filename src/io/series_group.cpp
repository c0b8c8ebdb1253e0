#include "io/series_group.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "io/config_attributes.hpp"
#include "io/run_file_checksums.hpp"
#include "io/io_error.hpp"

namespace hf {
namespace {

constexpr const char* kFieldsAttr = "series_fields";
constexpr const char* kChecksum = "checksum";

// Creates the groups on the way to `rel` under `base` and returns the last one with the leaf name.
h5::Id parent_of(hid_t base, const std::string& rel, std::string& leaf, const std::string& path) {
  const auto slash = rel.find_last_of('/');
  leaf = slash == std::string::npos ? rel : rel.substr(slash + 1);
  std::string sub = slash == std::string::npos ? "" : rel.substr(0, slash);
  h5::Id g = h5::open_group(base, ".", path);
  std::istringstream parts(sub);
  std::string part;
  while (std::getline(parts, part, '/')) {
    if (part.empty()) continue;
    g = h5::exists(g, part) ? h5::open_group(g, part, path) : h5::create_group(g, part, path);
  }
  return g;
}

h5::Id untimed_dcpl(const std::string& path) {
  h5::Id p(h5::check(H5Pcreate(H5P_DATASET_CREATE), path, "property list"), H5Pclose);
  H5Pset_obj_track_times(p, 0);
  return p;
}

// An extendible dataset [0, shape...] whose chunks are single rows (each written once).
h5::Id create_rows(hid_t parent, const std::string& leaf, hid_t type, const std::vector<hsize_t>& shape,
                   bool compress, const std::string& path) {
  std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{1};
  for (hsize_t s : shape) dims.push_back(s), max.push_back(s), chunk.push_back(s);
  h5::Id space(h5::check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), path, "dataspace"),
               H5Sclose);
  h5::Id dcpl = untimed_dcpl(path);
  H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  if (compress) {
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 4);
  }
  return h5::Id(h5::check(H5Dcreate2(parent, leaf.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), path,
                          "creating " + leaf),
                H5Dclose);
}

std::vector<hsize_t> row_shape_of(hid_t ds, const std::string& path) {
  const auto dims = h5::dims_of(ds, "a time-series dataset", path);
  return std::vector<hsize_t>(dims.begin() + 1, dims.end());
}

void set_rows(hid_t ds, hsize_t rows, const std::string& path) {
  std::vector<hsize_t> dims = h5::dims_of(ds, "a time-series dataset", path);
  dims.at(0) = rows;
  if (H5Dset_extent(ds, dims.data()) < 0) h5::fail(path, "resizing a time-series dataset");
}

}  // namespace

SeriesGroup SeriesGroup::create(hid_t file, const SeriesLayout& layout, const std::string& path) {
  if (h5::exists(file, layout.group)) throw IoError(path + ": " + layout.group + " exists already");
  SeriesGroup s;
  s.path_ = path;
  s.group_ = layout.group;
  h5::Id g = h5::create_group(file, layout.group, path);
  std::string names;
  for (const auto& [name, shape] : layout.fields) names += (names.empty() ? "" : ",") + name;
  // Fixed-length, as /config (config_attributes.hpp): nothing of run.h5 in the global heap.
  h5::write_string_attr(g, kFieldsAttr, names, path, h5::Text::Fixed);
  for (const auto& [k, v] : layout.attributes) h5::write_string_attr(g, k, v, path, h5::Text::Fixed);
  seal_string_attributes(g, path);
  for (const auto& [name, data] : layout.constants) {
    std::string leaf;
    h5::Id parent = parent_of(g, name, leaf, path);
    h5::write_dataset(parent, leaf, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data.size(), 0, data.data(), path);
  }
  s.time_ = create_rows(g, "time", H5T_IEEE_F64LE, {}, false, path);
  s.checksum_ = create_rows(g, kChecksum, H5T_STD_U64LE, {}, false, path);
  for (const auto& [name, shape] : layout.fields) {
    std::string leaf;
    h5::Id parent = parent_of(g, name, leaf, path);
    // Scalars per row are not worth a filter.
    s.fields_.push_back(create_rows(parent, leaf, H5T_IEEE_F32LE, shape, !shape.empty(), path));
    s.shapes_.push_back(shape);
  }
  s.group_id_ = std::move(g);
  return s;
}

SeriesGroup SeriesGroup::open(hid_t file, const std::string& group, const std::string& path) {
  SeriesGroup s;
  s.path_ = path;
  s.group_ = group;
  h5::Id g = h5::open_group(file, group, path);
  s.time_ = h5::open_dataset(g, "time", path);
  std::istringstream names(h5::read_string_attr(g, kFieldsAttr, path));
  std::string name;
  // Rows in chunks a kill kept out of the chunk index were never written (h5::written_rows).
  hsize_t len = h5::written_rows(s.time_, "time", path);
  // A record written before its rows carried checksums continues without them.
  if (h5::exists(g, kChecksum)) {
    s.checksum_ = h5::open_dataset(g, kChecksum, path);
    len = std::min(len, h5::written_rows(s.checksum_, kChecksum, path));
  }
  while (std::getline(names, name, ',')) {
    s.fields_.push_back(h5::open_dataset(g, name, path));
    s.shapes_.push_back(row_shape_of(s.fields_.back(), path));
    len = std::min(len, h5::written_rows(s.fields_.back(), name, path));
  }
  s.len_ = len;
  s.group_id_ = std::move(g);
  return s;
}

std::vector<std::string> SeriesGroup::find_all(hid_t file, const std::string& path) {
  std::vector<std::string> out;
  h5::Id root = h5::open_group(file, "/", path);
  for (const auto& name : h5::child_names(root, path)) {
    h5::Id obj(h5::check(H5Oopen(root, name.c_str(), H5P_DEFAULT), path, "opening /" + name), H5Oclose);
    if (H5Iget_type(obj) == H5I_GROUP && H5Aexists(obj, kFieldsAttr) > 0) out.push_back("/" + name);
  }
  return out;
}

std::vector<double> SeriesGroup::constant(const std::string& name) const {
  return h5::read_doubles(group_id_, name, path_);
}

hsize_t SeriesGroup::rows_through(double time) const {
  const std::vector<double> times = h5::read_doubles(group_id_, "time", path_);
  hsize_t rows = 0;
  while (rows < len_ && rows < times.size() && times[rows] <= time) ++rows;
  return rows;
}

void SeriesGroup::truncate_to(hsize_t rows) {
  rows = std::min(rows, len_);
  set_rows(time_, rows, path_);
  if (checksum_.valid()) set_rows(checksum_, rows, path_);
  for (auto& f : fields_) set_rows(f, rows, path_);
  len_ = rows;
}

void SeriesGroup::extend_and_write(hid_t ds, const std::vector<hsize_t>& shape, hid_t mem_type, const void* row) {
  std::vector<hsize_t> dims{len_ + 1}, start{len_}, count{1};
  for (hsize_t s : shape) dims.push_back(s), start.push_back(0), count.push_back(s);
  if (H5Dset_extent(ds, dims.data()) < 0) h5::fail(path_, "extending " + group_);
  h5::Id fspace(h5::check(H5Dget_space(ds), path_, "dataspace"), H5Sclose);
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  h5::Id mspace(h5::check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), path_, "dataspace"),
                H5Sclose);
  if (H5Dwrite(ds, mem_type, mspace, fspace, H5P_DEFAULT, row) < 0) h5::fail(path_, "writing " + group_);
}

void SeriesGroup::append(double time, const std::vector<const float*>& rows) {
  if (rows.size() != fields_.size())
    throw IoError(path_ + ": " + group_ + ": " + std::to_string(rows.size()) + " rows for " +
                  std::to_string(fields_.size()) + " fields");
  // Fields first, time last: a reader cuts to the length of time, so a row counts once complete.
  std::vector<std::pair<const float*, std::size_t>> summed;
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    extend_and_write(fields_[k], shapes_[k], H5T_NATIVE_FLOAT, rows[k]);
    hsize_t count = 1;
    for (hsize_t d : shapes_[k]) count *= d;
    summed.push_back({rows[k], count});
  }
  if (checksum_.valid()) {
    const std::uint64_t value = series_row_checksum(time, summed);
    extend_and_write(checksum_, {}, H5T_NATIVE_UINT64, &value);
  }
  extend_and_write(time_, {}, H5T_NATIVE_DOUBLE, &time);
  ++len_;
}

}  // namespace hf
