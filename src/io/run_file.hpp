#pragma once
// run.h5, the output contract of DESIGN.md: the simulator writes it, the analysis reads only it.
//
//   /config              one string attribute per resolved config value (`section.key`), plus
//                        `version`, `seed`, `threads` and caller-supplied provenance strings;
//                        u64 `checksum` of them all (config_attributes.hpp)
//   /grains/diameter     [N] float64 by grain id
//   /discharge/{time,grains_passed,mass_passed}   1-D float64, one length, chunked, extendible
//   /frames/NNNNNN       attribute `time` (float64); datasets, rows sorted by grain id:
//                        id uint32 [n], position/velocity/angular_velocity [n,3] and diameter [n]
//                        (float32 or float64 per output.precision), coordination uint16 [n]
//   /eulerian            optional: the in-situ Eulerian record (output.eulerian), a time-series
//                        group (series_group.hpp; layout in docs/ANALYSIS.md)
//   run.xdmf beside it   the frames for ParaView, rewritten (atomically) after each frame
//
// File format 1.8 (superblock and object headers of version 2, which HDF5 checksums), every
// group's attributes and links in its own header; /frames alone is a symbol-table group with a
// version-1 header (see below). Files written before session 11 are all version 1 and are read
// as well.
//
// Surviving kill -9. Without SWMR (which cannot create the per-frame groups) HDF5 promises
// nothing about a file between flushes: its metadata cache may write dirty B-tree nodes and
// heaps in place at any time, and freed file space may be reused while the copy on disk still
// points at it. The writer therefore (1) turns metadata-cache evictions off, so metadata reaches
// the disk only in H5Fflush, (2) creates the file with file-space strategy NONE, so no block the
// last flushed state refers to is ever reused, and (3) flushes after every frame. Between two
// flushes the bytes the on-disk superblock reaches are thus untouched and a killed run leaves
// the file as of its last frame. The remaining window is the H5Fflush itself (HDF5 orders its
// writes for SWMR only). To keep a kill inside it from reaching older frames, a frame is built
// as an anonymous group and flushed, then linked into /frames and flushed again; /frames gets
// a name heap that never moves and big symbol-table nodes, so linking only appends in place.
// What a torn flush can still leave: a half-written newest link, or /discharge datasets of
// different lengths (every record up to the shortest is valid; RunFileReader and
// reopen_for_resume cut to it). Measured: 1 torn discharge length in 400 kills of a writer
// that spends most of its time flushing, no damaged frame. The file first appears
// under its name complete (created as a temporary, flushed, then hard-linked), so a kill during
// creation leaves no half-made run.h5.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/particles.hpp"
#include "io/series_group.hpp"

namespace hf {

class RunFileWriter {
 public:
  // Creates `path` (and run.xdmf beside it). Refuses with IoError naming the file if either
  // exists. Frame precision from config "output.precision". /grains/diameter comes from
  // `grains` (every id 0..grains.next_id-1 must be present) or from `diameter_by_id`.
  // `provenance` adds attributes to /config (e.g. "fill.settled_time"); keys must not clash
  // with config keys.
  RunFileWriter(const std::string& path, const Config& config, const Particles& grains,
                const std::map<std::string, std::string>& provenance = {});
  RunFileWriter(const std::string& path, const Config& config, const std::vector<double>& diameter_by_id,
                const std::map<std::string, std::string>& provenance = {});

  // Opens an existing run file to continue from a checkpoint taken at `time`: deletes the
  // frames with time > `time` and the discharge records with time > `time` (exact
  // comparisons: the frame written at the checkpoint time itself is kept), and continues the
  // frame numbering after the last frame kept. A frame damaged by a kill is deleted too.
  // Nothing is cut before every frame and record has been read and checked, so a file refused
  // for a damaged or missing record (IoError) keeps them all; only a frame link count torn by a
  // kill has been repaired.
  static RunFileWriter reopen_for_resume(const std::string& path, double time);

  RunFileWriter(RunFileWriter&&) noexcept;
  RunFileWriter& operator=(RunFileWriter&&) noexcept;
  ~RunFileWriter();  // flushes and closes; errors then are logged, not thrown

  // Writes /frames/NNNNNN for the grains alive now. coordination[i] belongs to storage slot i.
  // Times must not decrease. Then writes buffered discharge records, flushes the file and
  // rewrites run.xdmf.
  void append_frame(double time, const Particles& grains, const std::vector<std::uint16_t>& coordination);

  // Buffers one discharge record; blocks of records are written as they fill and at every
  // frame and flush.
  void append_discharge(double time, double grains_passed, double mass_passed);

  // Time-series groups (series_group.hpp), such as the in-situ Eulerian record: created once,
  // one row appended per record, flushed with the file, truncated on resume with the frames.
  void create_series(const SeriesLayout& layout);
  bool has_series(const std::string& group) const;  // created, or found by reopen_for_resume
  std::vector<double> series_constant(const std::string& group, const std::string& name) const;
  void append_series(const std::string& group, double time, const std::vector<const float*>& rows);
  // Appends `value` to the /config attribute `key` (created when missing), space separated:
  // provenance that grows with each resume, such as the jobs that continued the run.
  void append_provenance(const std::string& key, const std::string& value);

  // Writes buffered records and flushes to disk. Call it before writing a checkpoint so that
  // the run file holds everything up to the checkpoint time.
  void flush();
  void close();  // flush and close; later calls other than close() throw

  const std::string& path() const;
  std::size_t next_frame_index() const;  // = number of frames when no frame was deleted

 private:
  struct State;
  explicit RunFileWriter(std::unique_ptr<State> s);
  std::unique_ptr<State> s_;
};

// Reads run.h5 (tests, tools). Accepts float32 and float64 frames.
class RunFileReader {
 public:
  explicit RunFileReader(const std::string& path);  // IoError if unreadable
  ~RunFileReader();
  RunFileReader(RunFileReader&&) noexcept;

  struct FrameInfo {
    std::size_t index;    // the NNNNNN of the group name
    double time;
    std::size_t grains;   // rows
    int float_bytes;      // 4 or 8
  };
  struct Frame {
    double time = 0;
    std::vector<std::uint32_t> id;
    std::vector<Vec3> position, velocity, angular_velocity;
    std::vector<double> diameter;
    std::vector<std::uint16_t> coordination;
  };
  struct Discharge {
    std::vector<double> time, grains_passed, mass_passed;
  };

  std::vector<FrameInfo> frames() const;  // in index order
  Frame frame(std::size_t index) const;   // by index (the NNNNNN), IoError if absent
  Discharge discharge() const;
  std::map<std::string, std::string> config() const;  // every string attribute of /config, verified against its checksum
  std::vector<double> grain_diameters() const;        // /grains/diameter

 private:
  std::string path_;
  long long file_;  // hid_t
};

}  // namespace hf
