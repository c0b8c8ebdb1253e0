#include "io/h5.hpp"

#include <algorithm>
#include <cstring>

namespace hf::h5 {

void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

namespace {
// The stack from the API call down to where HDF5 found the fault: the first says what failed
// ("unable to open file"), the last why ("truncated file: eof = ...").
struct Causes {
  std::string first, last;
};
herr_t collect_causes(unsigned n, const H5E_error2_t* e, void* out) {
  auto* c = static_cast<Causes*>(out);
  if (!e->desc) return 0;
  if (n == 0) c->first = e->desc;
  c->last = e->desc;
  return 0;
}
}  // namespace

std::string take_error() {
  Causes c;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_causes, &c);
  H5Eclear2(H5E_DEFAULT);
  std::string detail = c.first;
  if (!c.last.empty() && c.last != c.first) detail += " (" + c.last + ")";
  std::replace(detail.begin(), detail.end(), '\n', ' ');  // HDF5's write errors span lines
  return detail;
}

void fail(const std::string& file, const std::string& what) {
  const std::string detail = take_error();
  throw IoError(file + ": " + what + (detail.empty() ? "" : ": " + detail));
}

hid_t check(hid_t v, const std::string& file, const std::string& what) {
  if (v < 0) fail(file, what);
  return v;
}

bool exists(hid_t loc, const std::string& path) {
  // H5Lexists fails on a missing intermediate component, so walk the components.
  std::string partial;
  std::size_t start = 0;
  if (!path.empty() && path[0] == '/') partial = "/", start = 1;
  while (start <= path.size()) {
    const auto slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!part.empty()) {
      partial += (partial.empty() || partial.back() == '/' ? "" : "/") + part;
      if (H5Lexists(loc, partial.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

Id open_group(hid_t loc, const std::string& name, const std::string& file) {
  return Id(check(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), file, "opening group " + name), H5Gclose);
}

Id header_group_props(const std::string& file) {
  // HDF5 caps both at 65535 (a 16-bit count in the header).
  constexpr unsigned kMostInHeader = 65535;
  Id p(check(H5Pcreate(H5P_GROUP_CREATE), file, "group creation list"), H5Pclose);
  if (H5Pset_obj_track_times(p, 0) < 0 || H5Pset_attr_phase_change(p, kMostInHeader, kMostInHeader - 1) < 0 ||
      H5Pset_link_phase_change(p, kMostInHeader, kMostInHeader - 1) < 0)
    fail(file, "group creation list");
  return p;
}

Id create_group(hid_t loc, const std::string& name, const std::string& file) {
  const Id gcpl = header_group_props(file);
  return Id(check(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), file, "creating group " + name),
            H5Gclose);
}

Id open_dataset(hid_t loc, const std::string& name, const std::string& file) {
  return Id(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), file, "opening dataset " + name), H5Dclose);
}

namespace {
Id string_type(const std::string& value, Text text, const std::string& file) {
  Id type(check(H5Tcopy(H5T_C_S1), file, "string type"), H5Tclose);
  if (text == Text::Variable) {
    H5Tset_size(type, H5T_VARIABLE);
  } else {
    if (value.find('\0') != std::string::npos) throw IoError(file + ": a fixed-length string holds a NUL byte");
    H5Tset_size(type, std::max<std::size_t>(1, value.size()));  // HDF5 has no string of size 0
    H5Tset_strpad(type, H5T_STR_NULLPAD);
  }
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}
// What H5Awrite / H5Dwrite take for a string of `type`: a pointer to the pointer, or the bytes.
const void* string_buffer(const std::string& value, Text text, const char*& p) {
  p = value.c_str();
  return text == Text::Variable ? static_cast<const void*>(&p) : static_cast<const void*>(p);
}
}  // namespace

void write_string_attr(hid_t obj, const std::string& name, const std::string& value, const std::string& file,
                       Text text) {
  Id type = string_type(value, text, file);
  Id space(check(H5Screate(H5S_SCALAR), file, "scalar space"), H5Sclose);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Id attr(check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), file, "creating attribute " + name),
          H5Aclose);
  const char* p = nullptr;
  if (H5Awrite(attr, type, string_buffer(value, text, p)) < 0) fail(file, "writing attribute " + name);
}

namespace {
std::string read_string_attr_id(hid_t attr, const std::string& name, const std::string& file) {
  Id ftype(check(H5Aget_type(attr), file, "type of attribute " + name), H5Tclose);
  if (H5Tget_class(ftype) != H5T_STRING) throw IoError(file + ": attribute " + name + " is not a string");
  Id mtype(check(H5Tcopy(H5T_C_S1), file, "string type"), H5Tclose);
  H5Tset_cset(mtype, H5Tget_cset(ftype));  // HDF5 converts no character sets
  if (H5Tis_variable_str(ftype) > 0) {
    H5Tset_size(mtype, H5T_VARIABLE);
    char* p = nullptr;
    if (H5Aread(attr, mtype, &p) < 0) fail(file, "reading attribute " + name);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(ftype);
  H5Tset_size(mtype, size + 1);
  std::string buf(size + 1, '\0');
  if (H5Aread(attr, mtype, buf.data()) < 0) fail(file, "reading attribute " + name);
  return std::string(buf.c_str());
}
}  // namespace

std::string read_string_attr(hid_t obj, const std::string& name, const std::string& file) {
  Id attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), file, "opening attribute " + name), H5Aclose);
  return read_string_attr_id(attr, name, file);
}

void write_string_dataset(hid_t loc, const std::string& name, const std::string& value, const std::string& file,
                          Text text) {
  Id type = string_type(value, text, file);
  Id space(check(H5Screate(H5S_SCALAR), file, "scalar space"), H5Sclose);
  Id ds(check(H5Dcreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file,
              "creating dataset " + name),
        H5Dclose);
  const char* p = nullptr;
  if (H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, string_buffer(value, text, p)) < 0)
    fail(file, "writing dataset " + name);
}

std::string read_string_dataset(hid_t loc, const std::string& name, const std::string& file) {
  Id ds = open_dataset(loc, name, file);
  Id ftype(check(H5Dget_type(ds), file, "type of " + name), H5Tclose);
  if (H5Tget_class(ftype) != H5T_STRING) throw IoError(file + ": dataset " + name + " is not a string");
  Id mtype(check(H5Tcopy(H5T_C_S1), file, "string type"), H5Tclose);
  H5Tset_cset(mtype, H5Tget_cset(ftype));
  if (H5Tis_variable_str(ftype) > 0) {
    H5Tset_size(mtype, H5T_VARIABLE);
    char* p = nullptr;
    if (H5Dread(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0) fail(file, "reading dataset " + name);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(ftype);
  H5Tset_size(mtype, size);
  H5Tset_strpad(mtype, H5T_STR_NULLPAD);
  std::string buf(size, '\0');
  if (H5Dread(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0) fail(file, "reading dataset " + name);
  return std::string(buf.c_str());
}

namespace {
template <class T>
void write_scalar_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, T value,
                       const std::string& file) {
  Id space(check(H5Screate(H5S_SCALAR), file, "scalar space"), H5Sclose);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Id attr(check(H5Acreate2(obj, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT), file,
                "creating attribute " + name),
          H5Aclose);
  if (H5Awrite(attr, mem_type, &value) < 0) fail(file, "writing attribute " + name);
}
template <class T>
T read_scalar_attr(hid_t obj, const std::string& name, hid_t mem_type, const std::string& file) {
  Id attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), file, "opening attribute " + name), H5Aclose);
  T value{};
  if (H5Aread(attr, mem_type, &value) < 0) fail(file, "reading attribute " + name);
  return value;
}
}  // namespace

void write_double_attr(hid_t obj, const std::string& name, double value, const std::string& file) {
  write_scalar_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value, file);
}
double read_double_attr(hid_t obj, const std::string& name, const std::string& file) {
  return read_scalar_attr<double>(obj, name, H5T_NATIVE_DOUBLE, file);
}
void write_u64_attr(hid_t obj, const std::string& name, std::uint64_t value, const std::string& file) {
  write_scalar_attr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, value, file);
}
std::uint64_t read_u64_attr(hid_t obj, const std::string& name, const std::string& file) {
  return read_scalar_attr<std::uint64_t>(obj, name, H5T_NATIVE_UINT64, file);
}

namespace {
struct AttrWalk {
  std::map<std::string, std::string>* out;
  const std::string* file;
  std::string error;
};
herr_t collect_attr(hid_t obj, const char* name, const H5A_info_t*, void* data) {
  auto* w = static_cast<AttrWalk*>(data);
  try {
    Id attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) return -1;
    Id type(H5Aget_type(attr), H5Tclose);
    if (H5Tget_class(type) == H5T_STRING) (*w->out)[name] = read_string_attr_id(attr, name, *w->file);
  } catch (const IoError& e) {
    w->error = e.what();
    return -1;
  }
  return 0;
}
}  // namespace

std::map<std::string, std::string> read_all_string_attrs(hid_t obj, const std::string& file) {
  std::map<std::string, std::string> out;
  AttrWalk w{&out, &file, {}};
  hsize_t idx = 0;
  if (H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attr, &w) < 0) {
    if (!w.error.empty()) throw IoError(w.error);
    fail(file, "reading attributes");
  }
  return out;
}

void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, std::size_t n,
                   std::size_t cols, const void* data, const std::string& file) {
  const hsize_t dims[2] = {n, cols};
  Id space(check(H5Screate_simple(cols ? 2 : 1, dims, nullptr), file, "dataspace of " + name), H5Sclose);
  Id ds(check(H5Dcreate2(loc, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file,
              "creating dataset " + name),
        H5Dclose);
  if (n > 0 && H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail(file, "writing dataset " + name);
}

std::vector<hsize_t> dims_of(hid_t ds, const std::string& name, const std::string& file) {
  Id space(check(H5Dget_space(ds), file, "dataspace of " + name), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail(file, "rank of " + name);
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

std::vector<hsize_t> dataset_dims(hid_t loc, const std::string& name, const std::string& file) {
  Id ds = open_dataset(loc, name, file);
  return dims_of(ds, name, file);
}

namespace {
// The bytes a chunk of `ds` must hold when it is stored as it is (no filter) and its elements are
// fixed-size numbers; 0 where no such size holds (filters, strings, compounds).
hsize_t unfiltered_numeric_chunk_bytes(hid_t ds, hid_t dcpl, const std::vector<hsize_t>& chunk) {
  if (H5Pget_nfilters(dcpl) != 0) return 0;
  Id type(H5Dget_type(ds), H5Tclose);
  if (!type.valid()) return 0;
  const H5T_class_t cls = H5Tget_class(type);
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) return 0;
  hsize_t bytes = H5Tget_size(type);
  for (hsize_t c : chunk) bytes *= c;
  return bytes;
}
}  // namespace

hsize_t written_rows(hid_t ds, const std::string& name, const std::string& file) {
  return written_rows(ds, dims_of(ds, name, file), name, file);
}

hsize_t written_rows(hid_t ds, const std::vector<hsize_t>& dims, const std::string& name, const std::string& file) {
  if (dims.empty()) return 1;  // a scalar
  Id dcpl(check(H5Dget_create_plist(ds), file, "creation list of " + name), H5Pclose);
  if (H5Pget_layout(dcpl) != H5D_CHUNKED) return dims[0];
  std::vector<hsize_t> chunk(dims.size()), offset(dims.size(), 0);
  if (H5Pget_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()) < 0) fail(file, "chunk shape of " + name);
  // The end of the file's allocated space as its superblock has it: an index entry written in a
  // flush the kill cut before the superblock points past it.
  haddr_t eoa = 0;
  {
    Id f(check(H5Iget_file_id(ds), file, "file of " + name), H5Fclose);
    if (H5Fget_eoa(f, &eoa) < 0) fail(file, "end of allocated space");
  }
  // The chunk index (a version-1 B-tree at format 1.8) carries no checksum, and HDF5 1.10 reads
  // an unfiltered chunk into a buffer of the size the index states: a damaged size makes its
  // H5Dread overrun that buffer (found by fuzzing). Every chunk of an unfiltered numeric dataset
  // holds exactly its shape's bytes, so any other size is damage.
  const hsize_t chunk_bytes = unfiltered_numeric_chunk_bytes(ds, dcpl, chunk);
  for (offset[0] = 0; offset[0] < dims[0]; offset[0] += chunk[0]) {
    unsigned filters = 0;
    haddr_t at = HADDR_UNDEF;
    hsize_t bytes = 0;
    if (H5Dget_chunk_info_by_coord(ds, offset.data(), &filters, &at, &bytes) < 0)
      fail(file, "chunk index of " + name);
    if (at == HADDR_UNDEF) return offset[0];
    // Before the end-of-file test: a damaged size must not pass for a chunk a kill cut off (a
    // kill leaves a chunk's size as HDF5 computed it).
    if (chunk_bytes && bytes != chunk_bytes)
      throw IoError(file + ": " + name + " is damaged: its chunk at row " + std::to_string(offset[0]) + " holds " +
                    std::to_string(bytes) + " bytes, where its shape needs " + std::to_string(chunk_bytes));
    if (at > eoa || bytes > eoa - at) return offset[0];
  }
  return dims[0];
}

void read_dataset(hid_t loc, const std::string& name, hid_t mem_type, void* out, const std::string& file) {
  Id ds = open_dataset(loc, name, file);
  if (H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) fail(file, "reading dataset " + name);
}

void read_rows(hid_t ds, const std::vector<hsize_t>& extent, hsize_t rows, hid_t mem_type, void* out,
               const std::string& name, const std::string& file) {
  std::vector<hsize_t> dims = extent;
  if (dims.empty() || rows == dims[0]) {
    if (H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) fail(file, "reading dataset " + name);
    return;
  }
  dims[0] = rows;
  if (rows == 0) return;
  Id fspace(check(H5Dget_space(ds), file, "dataspace of " + name), H5Sclose);
  const std::vector<hsize_t> start(dims.size(), 0);
  if (H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, dims.data(), nullptr) < 0)
    fail(file, "selecting the rows of " + name);
  Id mspace(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), file, "dataspace"), H5Sclose);
  if (H5Dread(ds, mem_type, mspace, fspace, H5P_DEFAULT, out) < 0) fail(file, "reading dataset " + name);
}

std::vector<double> read_doubles(hid_t loc, const std::string& name, const std::string& file) {
  Id ds = open_dataset(loc, name, file);
  return read_written_rows<double>(ds, H5T_NATIVE_DOUBLE, name, file);
}

std::vector<Vec3> read_vec3s(hid_t loc, const std::string& name, const std::string& file) {
  const auto dims = dataset_dims(loc, name, file);
  if (dims.size() != 2 || dims[1] != 3) throw IoError(file + ": dataset " + name + " is not of shape [n, 3]");
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  std::vector<Vec3> out(dims[0]);
  if (!out.empty()) read_dataset(loc, name, H5T_NATIVE_DOUBLE, out.data(), file);
  return out;
}

namespace {
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> child_names(hid_t group, const std::string& file) {
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &names) < 0) fail(file, "listing group");
  return names;
}

}  // namespace hf::h5
