#pragma once
#include <hdf5.h>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace hf::analysis {

// A run.h5 that does not follow the contract, or an HDF5 call that failed; the message names the object.
struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Owns one HDF5 identifier and closes it with the matching H5*close.
class H5Id {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Id() = default;
  H5Id(hid_t id, Closer closer, const std::string& what);  // throws FileError when id < 0
  ~H5Id() { reset(); }
  H5Id(H5Id&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  H5Id& operator=(H5Id&& o) noexcept;
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  void reset();

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

H5Id open_file_read(const std::string& path);
H5Id create_file(const std::string& path);  // truncates: callers decide about overwriting
H5Id open_group(hid_t loc, const std::string& name);
// A group known to be linked: if HDF5 cannot open it (at file format 1.8, the checksum of its
// header failed), "<what> is damaged: HDF5 cannot open it (<HDF5's reasons>)".
H5Id open_linked_group(hid_t loc, const std::string& name, const std::string& what);
H5Id create_group(hid_t loc, const std::string& name);
bool link_exists(hid_t loc, const std::string& path);

// Attributes of any type read back as text (strings as-is, numbers formatted), e.g. /config.
std::map<std::string, std::string> read_attributes_as_text(hid_t obj);
void write_string_attribute(hid_t obj, const std::string& name, const std::string& value, bool variable_length = true);
void write_double_attribute(hid_t obj, const std::string& name, double value);
double read_double_attribute(hid_t obj, const std::string& name);

std::vector<hsize_t> dataset_dims(hid_t loc, const std::string& name);
// Reads a whole dataset converted to double (HDF5 converts float32 and integer types). A dataset
// with a `checksum` attribute (ContentChecksum of its values as float64) is verified: FileError
// naming the file and the dataset when its values changed on disk.
std::vector<double> read_doubles(hid_t loc, const std::string& name);
std::vector<std::uint32_t> read_uint32(hid_t loc, const std::string& name);
std::vector<std::uint64_t> read_uint64(hid_t loc, const std::string& name);
// The file an HDF5 object lives in and the object's path in it, for messages.
std::string file_name(hid_t obj);
std::string object_name(hid_t obj);
// read_attributes_as_text of a group sealed with a `checksum` of its string attributes (/config,
// /eulerian), verified and without `checksum`: FileError "<what> is damaged: ..." on a mismatch.
std::map<std::string, std::string> read_verified_attributes(hid_t obj, const std::string& what);

// Writes a float64 (or float32 when `as_float` is set) dataset of the given shape, chunked and
// compressed when it is large.
void write_doubles(hid_t loc, const std::string& name, const std::vector<double>& data,
                   const std::vector<hsize_t>& dims, bool as_float = false);
void write_uint32(hid_t loc, const std::string& name, const std::vector<std::uint32_t>& data);
void write_uint16(hid_t loc, const std::string& name, const std::vector<std::uint16_t>& data);

// Names of the direct children of a group, sorted by name.
std::vector<std::string> child_names(hid_t group);

}  // namespace hf::analysis
