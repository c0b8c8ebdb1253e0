#include "run_file.hpp"

#include <algorithm>
#include <cmath>

#include "core/log.hpp"
#include "core/number_text.hpp"
#include "core/printable_text.hpp"
#include "io/run_file_checksums.hpp"

namespace hf::analysis {

RunFile::RunFile(const std::string& path) : path_(path), file_(open_file_read(path)) {
  if (!link_exists(file_, "/config")) throw FileError(path + ": missing group /config");
  {
    H5Id cfg = open_linked_group(file_, "/config", path + ": /config");
    config_ = read_verified_attributes(cfg, path + ": /config");
  }
  if (!link_exists(file_, "/grains/diameter")) throw FileError(path + ": missing dataset /grains/diameter");
  diameters_ = read_doubles(file_, "/grains/diameter");
  if (link_exists(file_, "/frames")) {
    H5Id frames = open_group(file_, "/frames");
    for (const auto& name : child_names(frames)) {
      // A run killed while writing a frame can leave it linked and incomplete: the frames before
      // it are sound, so it is left out, not the analysis refused.
      try {
        H5Id g = open_group(frames, name);
        const double time = read_double_attribute(g, "time");
        const auto n = dataset_dims(g, "id");
        const auto x = dataset_dims(g, "position"), v = dataset_dims(g, "velocity");
        const auto c = dataset_dims(g, "coordination");
        const bool whole = n.size() == 1 && x == std::vector<hsize_t>{n[0], 3} && v == x &&
                           c == std::vector<hsize_t>{n[0]};
        if (!whole) throw FileError("datasets of inconsistent shapes");
        frames_.push_back({name, time});
      } catch (const FileError& e) {
        log_warning(path + ": frame " + name + " is incomplete (" + e.what() + "), left out (a run killed while writing it?)");
      }
    }
  }
  std::stable_sort(frames_.begin(), frames_.end(), [](const FrameInfo& a, const FrameInfo& b) { return a.time < b.time; });
}

const std::string& RunFile::config_text(const std::string& key) const {
  auto it = config_.find(key);
  if (it == config_.end()) throw FileError(path_ + ": /config has no attribute '" + key + "'");
  return it->second;
}

double RunFile::config_real(const std::string& key) const {
  const std::string& text = config_text(key);
  const double v = whole_number(text);
  if (std::isnan(v)) throw FileError(path_ + ": /config attribute '" + key + "' = '" + printable(text) + "' is not a number");
  return v;
}

double RunFile::config_real(const std::string& key, double fallback) const {
  return config_.count(key) ? config_real(key) : fallback;
}

double RunFile::total_grain_mass() const {
  double m = 0;
  for (double d : diameters_) m += grain_volume(d);
  return m;
}

DischargeRecord RunFile::discharge() const {
  DischargeRecord r;
  if (!link_exists(file_, "/discharge/time")) return r;
  r.time = read_doubles(file_, "/discharge/time");
  if (!link_exists(file_, "/discharge/mass_passed")) throw FileError(path_ + ": missing dataset /discharge/mass_passed");
  r.mass_passed = read_doubles(file_, "/discharge/mass_passed");
  const bool counts = link_exists(file_, "/discharge/grains_passed");
  if (counts) r.grains_passed = read_doubles(file_, "/discharge/grains_passed");
  // A kill -9 during a flush can leave the datasets extended by different amounts, or extended
  // over a chunk the chunk index never got; the records up to the shortest length in written
  // chunks are all valid (the simulator writes data before lengths, and its own reader cuts the
  // same way).
  std::size_t n = std::min(r.time.size(), r.mass_passed.size());
  if (counts) n = std::min(n, r.grains_passed.size());
  const bool summed = counts && link_exists(file_, "/discharge/checksum");  // not in files written before
  const std::vector<std::uint64_t> written = summed ? read_uint64(file_, "/discharge/checksum") : std::vector<std::uint64_t>{};
  if (summed) n = std::min(n, written.size());
  if (r.time.size() != n || r.mass_passed.size() != n || (counts && r.grains_passed.size() != n)) {
    log_warning(path_ + ": /discharge datasets differ in length or end in a chunk never written (interrupted run); using the first " +
                std::to_string(n) + " records");
    r.time.resize(n);
    r.mass_passed.resize(n);
    if (counts) r.grains_passed.resize(n);
  }
  // Each record's checksum: its time, grains passed and mass passed (docs/ANALYSIS.md).
  for (std::size_t i = 0; summed && i < n; ++i) {
    const std::uint64_t sum = discharge_record_checksum(r.time[i], r.grains_passed[i], r.mass_passed[i]);
    if (sum != written[i])
      throw FileError(damaged_message(path_ + ": /discharge: the record at t = " + std::to_string(r.time[i]), "values", sum));
  }
  return r;
}

Frame RunFile::read_frame(std::size_t index) const {
  const FrameInfo& info = frames_.at(index);
  const std::string base = "/frames/" + info.name + "/";
  Frame f;
  f.time = info.time;
  f.id = read_uint32(file_, base + "id");
  const size_t n = f.id.size();
  const auto pos = read_doubles(file_, base + "position");
  const auto vel = read_doubles(file_, base + "velocity");
  auto coord = read_doubles(file_, base + "coordination");
  if (pos.size() != 3 * n || vel.size() != 3 * n || coord.size() != n)
    throw FileError(path_ + ": frame " + info.name + " has datasets of inconsistent lengths");
  f.resize(n);
  f.coordination = std::move(coord);
  for (size_t i = 0; i < n; ++i) {
    f.x[i] = pos[3 * i];
    f.y[i] = pos[3 * i + 1];
    f.z[i] = pos[3 * i + 2];
    f.vx[i] = vel[3 * i];
    f.vy[i] = vel[3 * i + 1];
    f.vz[i] = vel[3 * i + 2];
    const std::uint32_t id = f.id[i];
    // The simulator's watchdog stops a run before it writes a non-finite state, so one here is
    // damage, and the cell lists could not place it.
    auto refuse_unless_finite = [&](const double* v, const char* what) {
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
        throw FileError(path_ + ": frame " + info.name + " holds grain id " + std::to_string(id) + " with a " + what +
                        " that is not finite (" + fmt(v[0]) + ", " + fmt(v[1]) + ", " + fmt(v[2]) + ")");
    };
    refuse_unless_finite(&pos[3 * i], "position");
    refuse_unless_finite(&vel[3 * i], "velocity");
    if (id >= diameters_.size())
      throw FileError(path_ + ": frame " + info.name + " holds grain id " + std::to_string(id) +
                      " beyond /grains/diameter (" + std::to_string(diameters_.size()) + " grains)");
    f.volume[i] = grain_volume(diameters_[id]);
  }
  return f;
}

}  // namespace hf::analysis
