#pragma once
// A group of run.h5 holding records sampled in time, such as the in-situ Eulerian record
// (/eulerian, docs/ANALYSIS.md): GROUP/time [n] float64 and one float32 dataset [n, shape...]
// per field, one row per record; its constant datasets (grids, 1-D float64) and string
// attributes are written once, at creation. The group's attribute `series_fields` lists the
// fields, so that a resumed run can find and truncate every such group without knowing it.
// GROUP/checksum [n] uint64 holds each row's checksum (ContentChecksum of its time, then of each
// field's values as float64, in the order of `series_fields`), which readers verify: HDF5
// checksums metadata, not raw data.
//
// Crash safety follows the run file's (run_file.hpp): rows are chunks of their own, written
// once each, and what reaches the disk between flushes is never referenced by the last
// flushed metadata. A kill can leave the fields one row longer than `time`; readers and a
// resume (rows_through, then truncate_to) keep the rows that `time`, `checksum` and every field hold.
#include <hdf5.h>

#include <map>
#include <string>
#include <vector>

#include "io/h5.hpp"

namespace hf {

struct SeriesLayout {
  std::string group;                                           // e.g. "/eulerian"
  std::map<std::string, std::string> attributes;               // written on the group
  std::map<std::string, std::vector<double>> constants;        // relative path -> 1-D float64
  std::vector<std::pair<std::string, std::vector<hsize_t>>> fields;  // relative path -> row shape
};

class SeriesGroup {
 public:
  // Creates the group in `file` (IoError if it exists).
  static SeriesGroup create(hid_t file, const SeriesLayout& layout, const std::string& path);
  // Opens an existing group for appending; its fields come from `series_fields`.
  static SeriesGroup open(hid_t file, const std::string& group, const std::string& path);
  // Groups directly under the root that carry `series_fields`.
  static std::vector<std::string> find_all(hid_t file, const std::string& path);

  // The records with time <= `time` (exact comparison); reads, changes nothing.
  hsize_t rows_through(double time) const;
  // Cuts every dataset to its first `rows` records (at most its length).
  void truncate_to(hsize_t rows);
  // rows[k]: the row of the k-th field, as many floats as its shape holds.
  void append(double time, const std::vector<const float*>& rows);
  std::vector<double> constant(const std::string& name) const;  // a constant dataset, by relative path

 private:
  std::string path_, group_;
  h5::Id group_id_, time_, checksum_;  // checksum_ invalid in a record written before rows had one
  std::vector<h5::Id> fields_;
  std::vector<std::vector<hsize_t>> shapes_;  // row shape of each field
  hsize_t len_ = 0;
  void extend_and_write(hid_t ds, const std::vector<hsize_t>& shape, hid_t mem_type, const void* row);
};

}  // namespace hf
