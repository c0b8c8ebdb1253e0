#include "hdf5_util.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

#include "io/h5.hpp"
#include "io/io_error.hpp"
#include "io/run_file_checksums.hpp"

namespace hf::analysis {
namespace {

// HDF5 prints its own error stack by default; library code never prints, so errors become exceptions.
void silence_hdf5() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw FileError("HDF5 error: " + what);
}

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

H5Id::H5Id(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer) {
  if (id >= 0) return;
  const std::string why = h5::take_error();  // e.g. HDF5's checksum of a damaged header
  throw FileError("HDF5 error: " + what + (why.empty() ? "" : ": " + why));
}

H5Id& H5Id::operator=(H5Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = -1;
  }
  return *this;
}

void H5Id::reset() {
  if (id_ >= 0 && closer_) closer_(id_);
  id_ = -1;
}

H5Id open_file_read(const std::string& path) {
  silence_hdf5();
  return H5Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "cannot open '" + path + "' as HDF5");
}

H5Id create_file(const std::string& path) {
  silence_hdf5();
  return H5Id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
              "cannot create '" + path + "'");
}

H5Id open_group(hid_t loc, const std::string& name) {
  return H5Id(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, "cannot open group '" + name + "'");
}

H5Id open_linked_group(hid_t loc, const std::string& name, const std::string& what) {
  const hid_t id = H5Gopen2(loc, name.c_str(), H5P_DEFAULT);
  if (id < 0) throw FileError(what + " is damaged: HDF5 cannot open it (" + h5::take_error() + ")");
  return H5Id(id, H5Gclose, "");
}

H5Id create_group(hid_t loc, const std::string& name) {
  return H5Id(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
              "cannot create group '" + name + "'");
}

bool link_exists(hid_t loc, const std::string& path) {
  // Walk the path so that a missing intermediate group is "absent", not an error.
  std::string partial;
  std::istringstream is(path);
  std::string part;
  while (std::getline(is, part, '/')) {
    if (part.empty()) {
      partial = "/";
      continue;
    }
    partial += (partial.empty() || partial.back() == '/') ? part : "/" + part;
    const htri_t exists = H5Lexists(loc, partial.c_str(), H5P_DEFAULT);
    if (exists == 0) return false;
    if (exists < 0) {  // a group on the way HDF5 cannot read (e.g. its header's checksum failed)
      const std::string why = h5::take_error();
      throw FileError(file_name(loc) + ": HDF5 cannot look up " + partial + " (" + why + "): the file is damaged");
    }
  }
  return true;
}

namespace {
herr_t collect_attribute(hid_t obj, const char* name, const H5A_info_t*, void* out) {
  auto& map = *static_cast<std::map<std::string, std::string>*>(out);
  hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  if (attr < 0) return -1;
  hid_t type = H5Aget_type(attr);
  hid_t space = H5Aget_space(attr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::string value;
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_STRING) {
    if (H5Tis_variable_str(type) > 0) {
      hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, H5T_VARIABLE);
      // HDF5 will not convert between character sets: read UTF-8 (the simulator's) as UTF-8.
      H5Tset_cset(mem, H5Tget_cset(type));
      char* s = nullptr;
      if (n == 1 && H5Aread(attr, mem, &s) >= 0 && s) {
        value = s;
        H5free_memory(s);
      }
      H5Tclose(mem);
    } else {
      // One more byte than stored: a null-terminated memory type of the stored size would drop the
      // last character of a null-padded (h5py-style) string.
      const size_t size = H5Tget_size(type) + 1;
      std::string buf(size * std::max<hssize_t>(n, 1), '\0');
      hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, size);
      H5Tset_strpad(mem, H5T_STR_NULLTERM);
      H5Tset_cset(mem, H5Tget_cset(type));
      if (H5Aread(attr, mem, buf.data()) >= 0) value = buf.substr(0, size);
      H5Tclose(mem);
      value = value.substr(0, value.find('\0'));
    }
  } else if (cls == H5T_INTEGER || cls == H5T_FLOAT) {
    std::vector<double> v(std::max<hssize_t>(n, 1));
    if (H5Aread(attr, H5T_NATIVE_DOUBLE, v.data()) >= 0) {
      for (size_t i = 0; i < v.size(); ++i) value += (i ? " " : "") + format_number(v[i]);
    }
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(attr);
  map[name] = value;
  return 0;
}
}  // namespace

std::map<std::string, std::string> read_attributes_as_text(hid_t obj) {
  std::map<std::string, std::string> out;
  hsize_t idx = 0;
  check(H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attribute, &out), "reading attributes");
  return out;
}

void write_string_attribute(hid_t obj, const std::string& name, const std::string& value, bool variable_length) {
  H5Id type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  if (variable_length) {
    check(H5Tset_size(type, H5T_VARIABLE), "string type");
  } else {
    check(H5Tset_size(type, std::max<size_t>(value.size(), 1)), "string type");
    H5Tset_strpad(type, H5T_STR_NULLPAD);
  }
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  H5Id attr(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
            "cannot create attribute '" + name + "'");
  if (variable_length) {
    const char* s = value.c_str();
    check(H5Awrite(attr, type, &s), "writing attribute '" + name + "'");
  } else {
    std::string padded = value.empty() ? std::string(1, '\0') : value;
    check(H5Awrite(attr, type, padded.data()), "writing attribute '" + name + "'");
  }
}

void write_double_attribute(hid_t obj, const std::string& name, double value) {
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  H5Id attr(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
            "cannot create attribute '" + name + "'");
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "writing attribute '" + name + "'");
}

double read_double_attribute(hid_t obj, const std::string& name) {
  H5Id attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "missing attribute '" + name + "'");
  double v = 0;
  check(H5Aread(attr, H5T_NATIVE_DOUBLE, &v), "reading attribute '" + name + "'");
  return v;
}

std::vector<hsize_t> dataset_dims(hid_t loc, const std::string& name) {
  H5Id ds(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, "missing dataset '" + name + "'");
  H5Id space(H5Dget_space(ds), H5Sclose, "dataspace of '" + name + "'");
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::max(rank, 0));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

namespace {
// H5Fget_name and H5Iget_name: the length first, then the text.
std::string name_of(ssize_t (*get)(hid_t, char*, size_t), hid_t obj) {
  const ssize_t n = get(obj, nullptr, 0);
  if (n <= 0) return "?";
  std::string name(static_cast<std::size_t>(n) + 1, '\0');
  get(obj, name.data(), name.size());
  name.resize(static_cast<std::size_t>(n));
  return name;
}
}  // namespace

std::string file_name(hid_t obj) { return name_of(H5Fget_name, obj); }
std::string object_name(hid_t obj) { return name_of(H5Iget_name, obj); }

namespace {
// The u64 attribute `checksum` of an object (docs/ANALYSIS.md "Checksums in run.h5"), if it has one.
std::optional<std::uint64_t> read_checksum_attribute(hid_t obj) {
  if (H5Aexists(obj, "checksum") <= 0) return std::nullopt;
  H5Id attr(H5Aopen(obj, "checksum", H5P_DEFAULT), H5Aclose, "attribute 'checksum' of '" + object_name(obj) + "'");
  std::uint64_t written = 0;
  check(H5Aread(attr, H5T_NATIVE_UINT64, &written), "reading the checksum of '" + object_name(obj) + "'");
  return written;
}
}  // namespace

std::map<std::string, std::string> read_verified_attributes(hid_t obj, const std::string& what) {
  auto attributes = read_attributes_as_text(obj);
  // Groups written before their attributes had a checksum are read unverified.
  if (const auto written = read_checksum_attribute(obj)) {
    attributes.erase("checksum");
    const std::uint64_t sum = attributes_checksum(attributes);
    if (sum != *written) throw FileError(damaged_message(what, "attributes", sum));
  }
  return attributes;
}

namespace {
template <class T>
std::vector<T> read_all(hid_t loc, const std::string& name, hid_t memtype) {
  H5Id ds(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, "missing dataset '" + name + "'");
  std::vector<T> out;
  try {  // of a chunked dataset, the rows in chunks that reached the disk
    out = h5::read_written_rows<T>(ds, memtype, name, file_name(ds));
  } catch (const IoError& e) {
    throw FileError(e.what());
  }
  // A dataset written with the checksum of its values (run.h5's frames) is refused when they
  // changed on disk; HDF5 checksums metadata, not raw data.
  if (const auto written = read_checksum_attribute(ds)) {
    const std::uint64_t sum = values_checksum(out.data(), out.size());
    if (sum != *written)
      throw FileError(damaged_message(file_name(ds) + ": " + object_name(ds), "values", sum));
  }
  return out;
}

template <class T>
void write_all(hid_t loc, const std::string& name, const T* data, const std::vector<hsize_t>& dims,
               hid_t filetype, hid_t memtype) {
  H5Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, "dataspace");
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  H5Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset properties");
  // Large maps are chunked and deflated: analysis.h5 holds space-time diagrams of millions of values.
  if (total > (1u << 16) && !dims.empty()) {
    std::vector<hsize_t> chunk(dims);
    hsize_t size = total;
    for (size_t i = 0; i < chunk.size() && size > (1u << 16); ++i) {
      while (chunk[i] > 1 && size > (1u << 16)) {
        size /= chunk[i];
        chunk[i] = (chunk[i] + 1) / 2;
        size *= chunk[i];
      }
    }
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 1);
  }
  H5Id ds(H5Dcreate2(loc, name.c_str(), filetype, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
          "cannot create dataset '" + name + "'");
  if (total > 0) check(H5Dwrite(ds, memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "writing '" + name + "'");
}
}  // namespace

std::vector<double> read_doubles(hid_t loc, const std::string& name) {
  return read_all<double>(loc, name, H5T_NATIVE_DOUBLE);
}

std::vector<std::uint32_t> read_uint32(hid_t loc, const std::string& name) {
  return read_all<std::uint32_t>(loc, name, H5T_NATIVE_UINT32);
}

std::vector<std::uint64_t> read_uint64(hid_t loc, const std::string& name) {
  return read_all<std::uint64_t>(loc, name, H5T_NATIVE_UINT64);
}

void write_doubles(hid_t loc, const std::string& name, const std::vector<double>& data,
                   const std::vector<hsize_t>& dims, bool as_float) {
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  if (total != data.size()) throw FileError("internal: shape of '" + name + "' does not match its data");
  write_all(loc, name, data.data(), dims, as_float ? H5T_IEEE_F32LE : H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void write_uint32(hid_t loc, const std::string& name, const std::vector<std::uint32_t>& data) {
  write_all(loc, name, data.data(), {data.size()}, H5T_STD_U32LE, H5T_NATIVE_UINT32);
}

void write_uint16(hid_t loc, const std::string& name, const std::vector<std::uint16_t>& data) {
  write_all(loc, name, data.data(), {data.size()}, H5T_STD_U16LE, H5T_NATIVE_UINT16);
}

namespace {
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> child_names(hid_t group) {
  std::vector<std::string> names;
  hsize_t idx = 0;
  check(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &names), "listing group");
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace hf::analysis
