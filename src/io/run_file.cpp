#include "io/run_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "core/log.hpp"
#include "io/config_attributes.hpp"
#include "io/run_file_checksums.hpp"
#include "io/h5.hpp"
#include "io/series_group.hpp"
#include "io/xdmf.hpp"

namespace hf {
namespace {

constexpr hsize_t kDischargeBlock = 1024;   // records per write
// Records per chunk (4 KiB): a reference run's 700 records fill two. New chunks, which update
// the chunk index in place, stay rare, and a short run's file is not mostly unused chunk space.
constexpr hsize_t kDischargeChunk = 512;
constexpr unsigned kFramesPerNode = 2048;   // entries of a symbol-table node of /frames
constexpr std::size_t kFrameHeapBytes = 128 * 1024;  // name heap of /frames: 16384 names of 8 bytes
const char* const kDischargeNames[3] = {"/discharge/time", "/discharge/grains_passed", "/discharge/mass_passed"};
// Each record's checksum (docs/ANALYSIS.md "Checksums in run.h5"); absent in files written before.
const char* const kDischargeChecksum = "/discharge/checksum";

std::string frame_name(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06zu", index);
  return buf;
}

// Metadata reaches the disk only in H5Fflush, and what it creates is at file format 1.8 (see
// run_file.hpp); 1.10 allowed, for the file-space strategy's message.
h5::Id file_access(const std::string& path) {
  h5::Id fapl(h5::check(H5Pcreate(H5P_FILE_ACCESS), path, "file access list"), H5Pclose);
  if (H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V110) < 0) h5::fail(path, "file format bounds");
  H5AC_cache_config_t mdc;
  mdc.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  if (H5Pget_mdc_config(fapl, &mdc) < 0) h5::fail(path, "reading metadata cache config");
  mdc.evictions_enabled = false;
  mdc.incr_mode = H5C_incr__off;
  mdc.flash_incr_mode = H5C_flash_incr__off;
  mdc.decr_mode = H5C_decr__off;
  if (H5Pset_mdc_config(fapl, &mdc) < 0) h5::fail(path, "setting metadata cache config");
  return fapl;
}

// Object timestamps off: the same run gives the same bytes.
h5::Id untimed(hid_t cls, const std::string& path) {
  h5::Id p(h5::check(H5Pcreate(cls), path, "property list"), H5Pclose);
  H5Pset_obj_track_times(p, 0);
  return p;
}

std::vector<double> diameters_of(const Particles& g) {
  std::vector<double> d(g.next_id, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < g.size(); ++i) d.at(g.id[i]) = 2.0 * g.radius[i];
  for (std::size_t k = 0; k < d.size(); ++k)
    if (std::isnan(d[k]))
      throw IoError("run file: grain id " + std::to_string(k) +
                    " is not among the grains given for /grains/diameter; pass the diameters by id");
  return d;
}

// A kill inside append_frame's second flush can leave the newest link on disk without the
// link count it gave its group (still 0, as when the group was anonymous): HDF5 then refuses
// to delete that link ("link count would be negative"), and a resume before that frame failed.
void repair_link_count(hid_t group, const std::string& path, const std::string& name) {
  H5O_info_t info;
  if (H5Oget_info2(group, &info, H5O_INFO_BASIC) < 0) h5::fail(path, "reading frame " + name + "'s link count");
  if (info.rc > 0) return;
  if (H5Oincr_refcount(group) < 0) h5::fail(path, "repairing frame " + name + "'s link count");
  log_warning(path + ": frame " + name + "'s link was torn by a kill; repaired");
}

}  // namespace

struct RunFileWriter::State {
  std::string path;
  std::string xdmf;
  h5::Id file;
  h5::Id frames;
  h5::Id discharge[3];
  h5::Id discharge_checksum;  // invalid in a file written before records had one
  std::map<std::string, SeriesGroup> series;
  hid_t float_type = H5T_IEEE_F32LE;
  int float_bytes = 4;
  std::size_t next_frame = 0;
  double last_time = -std::numeric_limits<double>::infinity();
  hsize_t discharge_len = 0;            // records in the file
  std::vector<double> pending[3];       // records not yet written
  std::vector<XdmfFrame> xdmf_frames;
  // Gather buffers reused from frame to frame.
  std::vector<double> dbuf;
  std::vector<float> fbuf;
  std::vector<std::uint32_t> ids;
  std::vector<std::uint16_t> coord;
  std::vector<std::size_t> order;

  void set_precision(const std::string& p) {
    float_bytes = p == "float64" ? 8 : 4;
    float_type = p == "float64" ? H5T_IEEE_F64LE : H5T_IEEE_F32LE;
  }
  void write_pending();
  void write_rows(hid_t ds, hid_t mem_type, hsize_t n, const void* data, const char* name);
  void flush_all();
  void require_open() const {
    if (!file.valid()) throw IoError(path + ": run file already closed");
  }
};

void RunFileWriter::State::write_rows(hid_t ds, hid_t mem_type, hsize_t n, const void* data, const char* name) {
  const hsize_t new_len = discharge_len + n;
  if (H5Dset_extent(ds, &new_len) < 0) h5::fail(path, std::string("extending ") + name);
  h5::Id fspace(h5::check(H5Dget_space(ds), path, "dataspace"), H5Sclose);
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, &discharge_len, nullptr, &n, nullptr);
  h5::Id mspace(h5::check(H5Screate_simple(1, &n, nullptr), path, "dataspace"), H5Sclose);
  if (H5Dwrite(ds, mem_type, mspace, fspace, H5P_DEFAULT, data) < 0) h5::fail(path, std::string("writing ") + name);
}

void RunFileWriter::State::write_pending() {
  const hsize_t n = pending[0].size();
  if (n == 0) return;
  for (int k = 0; k < 3; ++k) write_rows(discharge[k], H5T_NATIVE_DOUBLE, n, pending[k].data(), kDischargeNames[k]);
  if (discharge_checksum.valid()) {
    std::vector<std::uint64_t> sums(n);
    for (hsize_t r = 0; r < n; ++r) sums[r] = discharge_record_checksum(pending[0][r], pending[1][r], pending[2][r]);
    write_rows(discharge_checksum, H5T_NATIVE_UINT64, n, sums.data(), kDischargeChecksum);
  }
  for (auto& p : pending) p.clear();
  discharge_len += n;
}

void RunFileWriter::State::flush_all() {
  write_pending();
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) h5::fail(path, "flushing");
}

RunFileWriter::RunFileWriter(std::unique_ptr<State> s) : s_(std::move(s)) {}
RunFileWriter::RunFileWriter(RunFileWriter&&) noexcept = default;
RunFileWriter& RunFileWriter::operator=(RunFileWriter&&) noexcept = default;

RunFileWriter::RunFileWriter(const std::string& path, const Config& config, const Particles& grains,
                             const std::map<std::string, std::string>& provenance)
    : RunFileWriter(path, config, diameters_of(grains), provenance) {}

RunFileWriter::RunFileWriter(const std::string& path, const Config& config, const std::vector<double>& diameter_by_id,
                             const std::map<std::string, std::string>& provenance)
    : s_(std::make_unique<State>()) {
  namespace fs = std::filesystem;
  h5::quiet();
  State& s = *s_;
  s.path = path;
  s.xdmf = xdmf_path_for(path);
  if (fs::exists(path)) throw IoError(path + ": already exists; not overwritten (choose another output.file)");
  if (fs::exists(s.xdmf)) throw IoError(s.xdmf + ": already exists; not overwritten (choose another output.file)");
  s.set_precision(config.str("output.precision"));

  // Built under a temporary name, then linked into place once complete and flushed.
  const std::string tmp = path + ".tmp-" + std::to_string(getpid());
  h5::Id fcpl(h5::check(H5Pcreate(H5P_FILE_CREATE), path, "file creation list"), H5Pclose);
  if (H5Pset_file_space_strategy(fcpl, H5F_FSPACE_STRATEGY_NONE, 0, 1) < 0) h5::fail(path, "file space strategy");
  // Symbol-table nodes of kFramesPerNode entries: adding a frame appends to one in place,
  // and splits (whose writes can be torn by a kill) are rare.
  if (H5Pset_sym_k(fcpl, 16, kFramesPerNode / 2) < 0) h5::fail(path, "symbol table node size");
  if (H5Pset_link_phase_change(fcpl, 64, 63) < 0) h5::fail(path, "root group's link storage");
  h5::Id fapl = file_access(path);
  s.file = h5::Id(h5::check(H5Fcreate(tmp.c_str(), H5F_ACC_EXCL, fcpl, fapl), tmp, "creating"), H5Fclose);
  try {
    const auto gcpl = h5::header_group_props(path);
    const auto dcpl = untimed(H5P_DATASET_CREATE, path);
    {
      h5::Id cfg(h5::check(H5Gcreate2(s.file, "/config", H5P_DEFAULT, gcpl, H5P_DEFAULT), path, "creating /config"),
                 H5Gclose);
      write_config_attributes(cfg, config, provenance, path);
    }
    {
      h5::Id g(h5::check(H5Gcreate2(s.file, "/grains", H5P_DEFAULT, gcpl, H5P_DEFAULT), path, "creating /grains"),
               H5Gclose);
      const hsize_t n = diameter_by_id.size();
      h5::Id space(h5::check(H5Screate_simple(1, &n, nullptr), path, "dataspace"), H5Sclose);
      h5::Id ds(h5::check(H5Dcreate2(g, "diameter", H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), path,
                          "creating /grains/diameter"),
                H5Dclose);
      if (n && H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, diameter_by_id.data()) < 0)
        h5::fail(path, "writing /grains/diameter");
      h5::write_u64_attr(ds, "checksum", values_checksum(diameter_by_id.data(), n), path);
    }
    {
      h5::Id g(h5::check(H5Gcreate2(s.file, "/discharge", H5P_DEFAULT, gcpl, H5P_DEFAULT), path, "creating /discharge"),
               H5Gclose);
      const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
      h5::Id space(h5::check(H5Screate_simple(1, &zero, &unlimited), path, "dataspace"), H5Sclose);
      auto chunked = untimed(H5P_DATASET_CREATE, path);
      H5Pset_chunk(chunked, 1, &kDischargeChunk);
      for (int k = 0; k < 3; ++k)
        s.discharge[k] = h5::Id(h5::check(H5Dcreate2(s.file, kDischargeNames[k], H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                                     chunked, H5P_DEFAULT),
                                          path, std::string("creating ") + kDischargeNames[k]),
                                H5Dclose);
      s.discharge_checksum = h5::Id(h5::check(H5Dcreate2(s.file, kDischargeChecksum, H5T_STD_U64LE, space, H5P_DEFAULT,
                                                         chunked, H5P_DEFAULT),
                                              path, std::string("creating ") + kDischargeChecksum),
                                    H5Dclose);
    }
    {
      // The one object of the format before 1.8: a symbol-table group, whose name heap (big
      // enough for kFrameHeapBytes / 8 frames) never moves and whose nodes grow in place (see
      // append_frame); HDF5 makes that kind only at the earliest format.
      auto fgcpl = untimed(H5P_GROUP_CREATE, path);
      H5Pset_local_heap_size_hint(fgcpl, kFrameHeapBytes);
      if (H5Fset_libver_bounds(s.file, H5F_LIBVER_EARLIEST, H5F_LIBVER_V110) < 0) h5::fail(path, "file format bounds");
      s.frames = h5::Id(
          h5::check(H5Gcreate2(s.file, "/frames", H5P_DEFAULT, fgcpl, H5P_DEFAULT), path, "creating /frames"), H5Gclose);
      if (H5Fset_libver_bounds(s.file, H5F_LIBVER_V18, H5F_LIBVER_V110) < 0) h5::fail(path, "file format bounds");
    }
    if (H5Fflush(s.file, H5F_SCOPE_GLOBAL) < 0) h5::fail(path, "flushing");
    // link() refuses an existing target: no window in which another run's file is replaced.
    if (::link(tmp.c_str(), path.c_str()) != 0)
      throw IoError(path + ": cannot create (" + std::strerror(errno) + "); not overwritten");
    ::unlink(tmp.c_str());
    write_xdmf(s.xdmf, fs::path(path).filename().string(), s.xdmf_frames);
  } catch (...) {
    s.frames.reset();
    for (auto& d : s.discharge) d.reset();
    s.discharge_checksum.reset();
    s.file.reset();
    ::unlink(tmp.c_str());
    throw;
  }
}

RunFileWriter RunFileWriter::reopen_for_resume(const std::string& path, double time) {
  h5::quiet();
  auto s = std::make_unique<State>();
  s->path = path;
  s->xdmf = xdmf_path_for(path);
  if (!std::filesystem::exists(path)) throw IoError(path + ": cannot resume: no such run file");
  h5::Id fapl = file_access(path);
  s->file = h5::Id(h5::check(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl), path, "opening for resume"), H5Fclose);
  {
    h5::Id cfg = h5::open_group(s->file, "/config", path);
    s->set_precision(h5::read_string_attr(cfg, "output.precision", path));
  }
  s->frames = h5::open_group(s->file, "/frames", path);
  // Read and check all, then cut (run_file.hpp). A torn link count is repaired while the frame
  // is open, not later: closed at a count of 0, HDF5 would free the frame.
  std::vector<std::string> doomed, damage;
  bool any = false;
  std::size_t last_kept = 0;
  for (const auto& name : h5::child_names(s->frames, path)) {
    bool keep = false;
    double t = 0;
    std::size_t grains = 0;
    int bytes = s->float_bytes;
    try {
      h5::Id g = h5::open_group(s->frames, name, path);
      repair_link_count(g, path, name);
      t = h5::read_double_attr(g, "time", path);
      grains = h5::dataset_dims(g, "id", path).at(0);
      h5::Id ds = h5::open_dataset(g, "position", path);
      h5::Id type(H5Dget_type(ds), H5Tclose);
      bytes = static_cast<int>(H5Tget_size(type));
      keep = t <= time;
    } catch (const IoError& e) {
      damage.push_back(path + ": frame " + name + " is damaged and is deleted (" + e.what() + ")");
    }
    if (!keep) {
      doomed.push_back(name);
      continue;
    }
    const std::size_t index = std::stoul(name);
    if (!any || index > last_kept) last_kept = index;
    any = true;
    s->last_time = std::max(s->last_time, t);
    s->xdmf_frames.push_back({"/frames/" + name, t, grains, bytes});
  }
  s->next_frame = any ? last_kept + 1 : 0;

  hsize_t len = std::numeric_limits<hsize_t>::max();
  for (int k = 0; k < 3; ++k) {
    s->discharge[k] = h5::open_dataset(s->file, kDischargeNames[k], path);
    len = std::min<hsize_t>(len, h5::written_rows(s->discharge[k], kDischargeNames[k], path));
  }
  if (h5::exists(s->file, kDischargeChecksum)) {
    s->discharge_checksum = h5::open_dataset(s->file, kDischargeChecksum, path);
    len = std::min<hsize_t>(len, h5::written_rows(s->discharge_checksum, kDischargeChecksum, path));
  }
  const auto times = h5::read_doubles(s->file, kDischargeNames[0], path);
  hsize_t keep = 0;
  while (keep < len && times[keep] <= time) ++keep;
  std::vector<std::pair<std::string, hsize_t>> series_rows;
  for (const auto& group : SeriesGroup::find_all(s->file, path)) {
    SeriesGroup g = SeriesGroup::open(s->file, group, path);
    series_rows.emplace_back(group, g.rows_through(time));
    s->series.emplace(group, std::move(g));
  }

  for (const auto& message : damage) log_warning(message);
  for (const auto& name : doomed)
    if (H5Ldelete(s->frames, name.c_str(), H5P_DEFAULT) < 0) h5::fail(path, "deleting frame " + name);
  for (auto& d : s->discharge)
    if (H5Dset_extent(d, &keep) < 0) h5::fail(path, "truncating the discharge record");
  if (s->discharge_checksum.valid() && H5Dset_extent(s->discharge_checksum, &keep) < 0)
    h5::fail(path, "truncating the discharge record");
  s->discharge_len = keep;
  for (const auto& [group, rows] : series_rows) s->series.at(group).truncate_to(rows);
  s->flush_all();
  write_xdmf(s->xdmf, std::filesystem::path(path).filename().string(), s->xdmf_frames);
  return RunFileWriter(std::move(s));
}

RunFileWriter::~RunFileWriter() {
  if (!s_) return;
  try {
    close();
  } catch (const std::exception& e) {
    log(LogLevel::Error, e.what());
  }
}

const std::string& RunFileWriter::path() const { return s_->path; }
std::size_t RunFileWriter::next_frame_index() const { return s_->next_frame; }

void RunFileWriter::append_discharge(double time, double grains_passed, double mass_passed) {
  State& s = *s_;
  s.require_open();
  s.pending[0].push_back(time);
  s.pending[1].push_back(grains_passed);
  s.pending[2].push_back(mass_passed);
  if (s.pending[0].size() >= kDischargeBlock) s.write_pending();
}

void RunFileWriter::append_frame(double time, const Particles& p, const std::vector<std::uint16_t>& coordination) {
  State& s = *s_;
  s.require_open();
  const std::string& path = s.path;
  if (coordination.size() != p.size())
    throw IoError(path + ": frame at time " + std::to_string(time) + ": " + std::to_string(coordination.size()) +
                  " coordination numbers for " + std::to_string(p.size()) + " grains");
  if (!(time >= s.last_time))
    throw IoError(path + ": frame time " + std::to_string(time) + " before the previous frame's " +
                  std::to_string(s.last_time));
  const std::size_t n = p.size();

  // Rows in id order (a bucket pass: ids are below next_id).
  std::vector<std::size_t>& order = s.order;
  order.assign(p.next_id, std::numeric_limits<std::size_t>::max());
  for (std::size_t i = 0; i < n; ++i) order.at(p.id[i]) = i;
  std::size_t k = 0;
  for (std::size_t slot : order)
    if (slot != std::numeric_limits<std::size_t>::max()) order[k++] = slot;
  if (k != n) throw IoError(path + ": frame at time " + std::to_string(time) + ": duplicate grain ids");
  order.resize(n);

  // Two flushes per frame, so that a kill inside either leaves the older frames intact:
  // (1) the frame is built as an anonymous group, reachable from nothing on disk, and flushed;
  // (2) it is linked into /frames and flushed again. The second flush rewrites, in place,
  // only the /frames name heap and symbol-table node, appending to both, and the group's link
  // count; a kill inside it can at worst leave the newest link half-written, or written without
  // that count (reopen_for_resume repairs it).
  const std::string name = frame_name(s.next_frame);
  const auto gcpl = h5::header_group_props(path);
  const auto dcpl = untimed(H5P_DATASET_CREATE, path);
  h5::Id g(h5::check(H5Gcreate_anon(s.file, gcpl, H5P_DEFAULT), path, "creating frame " + name), H5Gclose);
  h5::write_double_attr(g, "time", time, path);

  // Each dataset carries the checksum of its values (docs/ANALYSIS.md "Checksums in run.h5"),
  // which the analysis verifies on reading: HDF5 checksums metadata, not raw data.
  auto write = [&](const char* ds_name, hid_t file_type, hid_t mem_type, std::size_t cols, const auto* data) {
    const hsize_t dims[2] = {n, cols};
    h5::Id space(h5::check(H5Screate_simple(cols ? 2 : 1, dims, nullptr), path, "dataspace"), H5Sclose);
    h5::Id ds(h5::check(H5Dcreate2(g, ds_name, file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), path,
                        "creating /frames/" + name + "/" + ds_name),
              H5Dclose);
    if (n && H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      h5::fail(path, "writing /frames/" + name + "/" + ds_name);
    h5::write_u64_attr(ds, "checksum", values_checksum(data, n * std::max<std::size_t>(cols, 1)), path);
  };
  s.ids.resize(n);
  for (std::size_t r = 0; r < n; ++r) s.ids[r] = p.id[order[r]];
  write("id", H5T_STD_U32LE, H5T_NATIVE_UINT32, 0, s.ids.data());
  // Rounded to float here (to nearest, as a C++ cast) so HDF5 gets the file type as is.
  const bool single = s.float_bytes == 4;
  const hid_t mem_float = single ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE;
  auto write_floats = [&](const char* ds_name, std::size_t cols, auto&& value) {
    const std::size_t width = std::max<std::size_t>(cols, 1);
    if (single) {
      s.fbuf.resize(width * n);
      for (std::size_t r = 0; r < n; ++r)
        for (std::size_t c = 0; c < width; ++c) s.fbuf[width * r + c] = static_cast<float>(value(order[r], c));
      write(ds_name, s.float_type, mem_float, cols, s.fbuf.data());
      return;
    }
    s.dbuf.resize(width * n);
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < width; ++c) s.dbuf[width * r + c] = value(order[r], c);
    write(ds_name, s.float_type, mem_float, cols, s.dbuf.data());
  };
  auto vec = [&](const std::vector<Vec3>& a) { return [&a](std::size_t i, std::size_t c) { return a[i][c]; }; };
  write_floats("position", 3, vec(p.position));
  write_floats("velocity", 3, vec(p.velocity));
  write_floats("angular_velocity", 3, vec(p.angular_velocity));
  write_floats("diameter", 0, [&](std::size_t i, std::size_t) { return 2.0 * p.radius[i]; });
  s.coord.resize(n);
  for (std::size_t r = 0; r < n; ++r) s.coord[r] = coordination[order[r]];
  write("coordination", H5T_STD_U16LE, H5T_NATIVE_UINT16, 0, s.coord.data());

  s.flush_all();
  if (H5Olink(g, s.frames, name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0) h5::fail(path, "linking frame " + name);
  g.reset();
  if (H5Fflush(s.file, H5F_SCOPE_GLOBAL) < 0) h5::fail(path, "flushing");
  s.xdmf_frames.push_back({"/frames/" + name, time, n, s.float_bytes});
  s.next_frame++;
  s.last_time = time;
  write_xdmf(s.xdmf, std::filesystem::path(path).filename().string(), s.xdmf_frames);
}

void RunFileWriter::create_series(const SeriesLayout& layout) {
  State& s = *s_;
  s.require_open();
  s.series.emplace(layout.group, SeriesGroup::create(s.file, layout, s.path));
}

bool RunFileWriter::has_series(const std::string& group) const { return s_->series.count(group) > 0; }

std::vector<double> RunFileWriter::series_constant(const std::string& group, const std::string& name) const {
  auto it = s_->series.find(group);
  if (it == s_->series.end()) throw IoError(s_->path + ": no time-series group " + group);
  return it->second.constant(name);
}

void RunFileWriter::append_series(const std::string& group, double time, const std::vector<const float*>& rows) {
  State& s = *s_;
  s.require_open();
  auto it = s.series.find(group);
  if (it == s.series.end()) throw IoError(s.path + ": no time-series group " + group);
  it->second.append(time, rows);
}

void RunFileWriter::append_provenance(const std::string& key, const std::string& value) {
  State& s = *s_;
  s.require_open();
  h5::Id cfg = h5::open_group(s.file, "/config", s.path);
  const std::string before = H5Aexists(cfg, key.c_str()) > 0 ? h5::read_string_attr(cfg, key, s.path) : "";
  h5::write_string_attr(cfg, key, before.empty() ? value : before + " " + value, s.path, h5::Text::Fixed);
  // A file written before /config had a checksum continues without one.
  if (H5Aexists(cfg, "checksum") > 0) seal_string_attributes(cfg, s.path);
}

void RunFileWriter::flush() {
  s_->require_open();
  s_->flush_all();
}

void RunFileWriter::close() {
  if (!s_ || !s_->file.valid()) return;
  s_->flush_all();
  s_->frames.reset();
  for (auto& d : s_->discharge) d.reset();
  s_->discharge_checksum.reset();
  s_->series.clear();
  const hid_t f = s_->file.release();  // closed here with a checked call
  if (H5Fclose(f) < 0) h5::fail(s_->path, "closing");
}

// ---------------------------------------------------------------------------------------------

RunFileReader::RunFileReader(const std::string& path) : path_(path) {
  h5::quiet();
  if (!std::filesystem::exists(path)) throw IoError(path + ": no such run file");
  file_ = h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "opening");
}

RunFileReader::~RunFileReader() {
  if (file_ >= 0) H5Fclose(file_);
}

RunFileReader::RunFileReader(RunFileReader&& o) noexcept : path_(std::move(o.path_)), file_(o.file_) { o.file_ = -1; }

std::vector<RunFileReader::FrameInfo> RunFileReader::frames() const {
  std::vector<FrameInfo> out;
  if (!h5::exists(file_, "/frames")) return out;
  h5::Id frames = h5::open_group(file_, "/frames", path_);
  for (const auto& name : h5::child_names(frames, path_)) {
    h5::Id g = h5::open_group(frames, name, path_);
    h5::Id ds = h5::open_dataset(g, "position", path_);
    h5::Id type(h5::check(H5Dget_type(ds), path_, "type of " + name), H5Tclose);
    out.push_back({std::stoul(name), h5::read_double_attr(g, "time", path_), h5::dataset_dims(g, "id", path_).at(0),
                   static_cast<int>(H5Tget_size(type))});
  }
  return out;  // names are zero-padded: name order is index order
}

RunFileReader::Frame RunFileReader::frame(std::size_t index) const {
  const std::string group = "/frames/" + frame_name(index);
  if (!h5::exists(file_, group)) throw IoError(path_ + ": no frame " + group);
  h5::Id g = h5::open_group(file_, group, path_);
  Frame f;
  f.time = h5::read_double_attr(g, "time", path_);
  f.id = h5::read_ints<std::uint32_t>(g, "id", H5T_NATIVE_UINT32, path_);
  f.position = h5::read_vec3s(g, "position", path_);
  f.velocity = h5::read_vec3s(g, "velocity", path_);
  f.angular_velocity = h5::read_vec3s(g, "angular_velocity", path_);
  f.coordination = h5::read_ints<std::uint16_t>(g, "coordination", H5T_NATIVE_UINT16, path_);
  if (h5::exists(g, "diameter")) f.diameter = h5::read_doubles(g, "diameter", path_);
  const std::size_t n = f.id.size();
  if (f.position.size() != n || f.velocity.size() != n || f.angular_velocity.size() != n ||
      f.coordination.size() != n || (!f.diameter.empty() && f.diameter.size() != n))
    throw IoError(path_ + ": " + group + " has datasets of different lengths");
  return f;
}

RunFileReader::Discharge RunFileReader::discharge() const {
  Discharge d;
  d.time = h5::read_doubles(file_, kDischargeNames[0], path_);
  d.grains_passed = h5::read_doubles(file_, kDischargeNames[1], path_);
  d.mass_passed = h5::read_doubles(file_, kDischargeNames[2], path_);
  // Lengths differ only after a kill tore the flush that extended them; the records up to the
  // shortest length in written chunks are all valid (raw data is written before the lengths).
  const std::size_t n = std::min({d.time.size(), d.grains_passed.size(), d.mass_passed.size()});
  if (d.time.size() != n || d.grains_passed.size() != n || d.mass_passed.size() != n) {
    log_warning(path_ + ": /discharge datasets differ in length or end in a chunk never written (interrupted run); using the first " +
                std::to_string(n) + " records");
    d.time.resize(n);
    d.grains_passed.resize(n);
    d.mass_passed.resize(n);
  }
  return d;
}

std::map<std::string, std::string> RunFileReader::config() const {
  h5::Id cfg = h5::open_group(file_, "/config", path_);
  auto attributes = h5::read_all_string_attrs(cfg, path_);
  // Files written before /config had a checksum are read unverified.
  if (H5Aexists(cfg, "checksum") > 0) {
    const std::uint64_t sum = attributes_checksum(attributes);
    if (sum != h5::read_u64_attr(cfg, "checksum", path_)) throw IoError(damaged_message(path_ + ": /config", "attributes", sum));
  }
  return attributes;
}

std::vector<double> RunFileReader::grain_diameters() const {
  return h5::read_doubles(file_, "/grains/diameter", path_);
}

}  // namespace hf
