#pragma once
// What the runner of a sweep point (`hopperflow sweep SWEEP.ini --point VALUE`: what the local
// sweep does for each point and what each Slurm array task runs) leaves in the point's folder,
// so that the state of a point can be told from its files alone (sweep/sweep_status.hpp):
//
//   point.state  the runner's last state, replaced atomically at each change (key = value lines:
//                state, step, exit, time, host, pid and the Slurm job ids under Slurm)
//   point.lock   locked (flock) by the runner and its children for as long as any of them
//                lives. The kernel releases the lock however they end (exit, kill -9, a crash;
//                on a network file system, a dead node's lock when the server reclaims it), so
//                point.state saying "running" with the lock free means the runner died before
//                it could say how it ended.
#include <optional>
#include <string>

#include "sweep/slurm_job.hpp"

namespace hf {

struct PointMarker {
  std::string state;  // "running", "finished", "failed" or "interrupted"
  std::string step;   // "run" or "analyze": the step in progress, or the one that ended the point
  int exit_code = 0;  // that step's exit status (for finished, failed, interrupted)
  std::string time;   // when it was written, UTC (ISO 8601)
  std::string host;
  long pid = 0;       // the runner's
  SlurmJob job;

  // A marker of this process now: time, host, pid and Slurm job filled in.
  static PointMarker now(const std::string& state, const std::string& step, int exit_code = 0);
};

std::string point_marker_path(const std::string& out_dir);
std::string point_lock_path(const std::string& out_dir);

// Atomic (a temporary file renamed over point.state). Throws IoError naming the file.
void write_point_marker(const std::string& out_dir, const PointMarker& marker);
// std::nullopt when there is no point.state (or it cannot be read).
std::optional<PointMarker> read_point_marker(const std::string& out_dir);

// The runner's hold on point.lock, released when the object goes (or the process ends).
class PointLock {
 public:
  // Takes the lock, waiting up to a second for a --status that is looking at it; std::nullopt
  // when another runner holds it. Throws IoError when point.lock cannot be created.
  static std::optional<PointLock> take(const std::string& out_dir);
  PointLock(PointLock&& other) noexcept;
  PointLock& operator=(PointLock&&) = delete;
  ~PointLock();

 private:
  explicit PointLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// Whether a live process holds the point's lock (false when there is no point.lock).
bool point_lock_held(const std::string& out_dir);

}  // namespace hf
