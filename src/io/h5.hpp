#pragma once
// Thin RAII layer over the HDF5 C API shared by the run file and the checkpoint.
// Every failure throws hf::IoError with the file name, what was being done and the
// outermost and innermost messages of HDF5's error stack (HDF5's own printing is switched off:
// library code never prints).
#include <hdf5.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "io/io_error.hpp"

namespace hf::h5 {

class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*closer)(hid_t)) : id_(id), close_(closer) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Id& operator=(Id&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t release() {  // gives up ownership without closing
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id;
  }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// Silences HDF5's automatic error printing for this thread (idempotent).
void quiet();
// "<HDF5's outermost message> (<its innermost>)" of this thread's error stack, which it clears;
// "" when the stack is empty.
std::string take_error();
// Throws IoError("<file>: <what>: " + take_error()).
[[noreturn]] void fail(const std::string& file, const std::string& what);
// Returns v, or throws when v < 0.
hid_t check(hid_t v, const std::string& file, const std::string& what);

bool exists(hid_t loc, const std::string& path);  // every component of path exists
Id open_group(hid_t loc, const std::string& name, const std::string& file);
// Group creation list: no timestamps (the same run gives the same bytes), and every attribute
// and link in the group's own object header, however many: at file format 1.8 that header is
// checksummed, where dense storage would add a fractal heap and B-trees to trust.
Id header_group_props(const std::string& file);
Id create_group(hid_t loc, const std::string& name, const std::string& file);  // with header_group_props
Id open_dataset(hid_t loc, const std::string& name, const std::string& file);

// Strings are written variable-length or fixed-length UTF-8; both kinds are read. Variable-length
// strings live in HDF5's global heap, which has no checksum and which HDF5 1.10 can loop on when
// its bytes are damaged: files that must detect damage (checkpoints, packings) write Fixed.
enum class Text { Variable, Fixed };
void write_string_attr(hid_t obj, const std::string& name, const std::string& value, const std::string& file,
                       Text text = Text::Variable);
std::string read_string_attr(hid_t obj, const std::string& name, const std::string& file);
// Scalar string datasets (for text too long for an attribute).
void write_string_dataset(hid_t loc, const std::string& name, const std::string& value, const std::string& file,
                          Text text = Text::Variable);
std::string read_string_dataset(hid_t loc, const std::string& name, const std::string& file);
void write_double_attr(hid_t obj, const std::string& name, double value, const std::string& file);
double read_double_attr(hid_t obj, const std::string& name, const std::string& file);
void write_u64_attr(hid_t obj, const std::string& name, std::uint64_t value, const std::string& file);
std::uint64_t read_u64_attr(hid_t obj, const std::string& name, const std::string& file);
std::map<std::string, std::string> read_all_string_attrs(hid_t obj, const std::string& file);

// Contiguous datasets of shape [n] or [n, cols], written from memory of `mem_type`
// into file type `file_type` (HDF5 converts, e.g. double -> float32).
void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, std::size_t n,
                   std::size_t cols, const void* data, const std::string& file);
// Reads a whole dataset converting to mem_type; returns its dims; out must be sized by the caller
// via the returned dims (two-pass) -- use the typed helpers below.
std::vector<hsize_t> dataset_dims(hid_t loc, const std::string& name, const std::string& file);
std::vector<hsize_t> dims_of(hid_t ds, const std::string& name, const std::string& file);  // of an open dataset
void read_dataset(hid_t loc, const std::string& name, hid_t mem_type, void* out, const std::string& file);
// Rows (along the first axis) of the open dataset `ds` (`name` for messages) that reached the
// disk: its extent, cut at the first
// chunk its chunk index does not hold or holds beyond the end of the file's allocated space. A
// kill inside a flush can leave an extent written and the index entry of its newest chunk not
// (those rows read as the fill value and were never written), or that entry written and the
// superblock's end of file not (reading it fails): HDF5 orders none of these writes. A dataset
// that is not chunked: its extent. Throws IoError for a chunk of an unfiltered numeric dataset
// whose size in the index is not its shape's: HDF5 would read it past its buffer.
hsize_t written_rows(hid_t ds, const std::string& name, const std::string& file);
// The same, given the dataset's extent `dims` (dims_of) when the caller has it already.
hsize_t written_rows(hid_t ds, const std::vector<hsize_t>& dims, const std::string& name, const std::string& file);
// Reads rows [0, rows) of `ds`, whose extent is `extent`, every column, into `out`.
void read_rows(hid_t ds, const std::vector<hsize_t>& extent, hsize_t rows, hid_t mem_type, void* out,
               const std::string& name, const std::string& file);
// The written rows of `ds` (written_rows), every column, read as `mem_type` (which is T).
template <class T>
std::vector<T> read_written_rows(hid_t ds, hid_t mem_type, const std::string& name, const std::string& file) {
  const std::vector<hsize_t> extent = dims_of(ds, name, file);
  const hsize_t rows = written_rows(ds, extent, name, file);
  hsize_t n = extent.empty() ? 1 : rows;
  for (std::size_t k = 1; k < extent.size(); ++k) n *= extent[k];
  std::vector<T> out(n);
  if (n) read_rows(ds, extent, rows, mem_type, out.data(), name, file);
  return out;
}

// The written rows only (written_rows), of a chunked dataset.
std::vector<double> read_doubles(hid_t loc, const std::string& name, const std::string& file);
std::vector<Vec3> read_vec3s(hid_t loc, const std::string& name, const std::string& file);
template <class T>
std::vector<T> read_ints(hid_t loc, const std::string& name, hid_t mem_type, const std::string& file) {
  const auto dims = dataset_dims(loc, name, file);
  std::vector<T> out(dims.empty() ? 0 : dims[0]);
  if (!out.empty()) read_dataset(loc, name, mem_type, out.data(), file);
  return out;
}

// Names of the links directly in a group, in name order.
std::vector<std::string> child_names(hid_t group, const std::string& file);

}  // namespace hf::h5
