#pragma once
#include <map>
#include <string>
#include <vector>

#include "frame.hpp"
#include "hdf5_util.hpp"

namespace hf::analysis {

struct FrameInfo {
  std::string name;  // group under /frames, e.g. "000042"
  double time = 0;
};

struct DischargeRecord {
  std::vector<double> time, grains_passed, mass_passed;
};

// Reader of the run.h5 contract (DESIGN.md "Output contract"); the analysis reads nothing else.
// HDF5 here is the serial library: one RunFile must be used from one thread at a time.
class RunFile {
 public:
  explicit RunFile(const std::string& path);  // throws FileError naming what is missing

  const std::string& path() const { return path_; }
  // /config attributes as text (config values, version, seed, threads).
  const std::map<std::string, std::string>& config() const { return config_; }
  const std::string& config_text(const std::string& key) const;  // throws FileError naming the key
  // A numeric config value; throws FileError naming the key and the text when it is not a number.
  double config_real(const std::string& key) const;
  double config_real(const std::string& key, double fallback) const;

  const std::vector<double>& diameters() const { return diameters_; }
  double total_grain_mass() const;  // density 1: sum of grain volumes
  const std::vector<FrameInfo>& frames() const { return frames_; }  // sorted by time
  DischargeRecord discharge() const;
  Frame read_frame(std::size_t index) const;
  hid_t handle() const { return file_; }  // for readers of optional groups (eulerian_record.hpp)

 private:
  std::string path_;
  H5Id file_;
  std::map<std::string, std::string> config_;
  std::vector<double> diameters_;
  std::vector<FrameInfo> frames_;
};

}  // namespace hf::analysis
