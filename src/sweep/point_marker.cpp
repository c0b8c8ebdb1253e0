#include "sweep/point_marker.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "core/utc_time.hpp"
#include "io/io_error.hpp"

namespace hf {

namespace fs = std::filesystem;

namespace {
std::string host_name() {
  char buf[256] = "";
  gethostname(buf, sizeof buf - 1);
  return buf;
}

int open_lock(const std::string& out_dir, int flags) { return ::open(point_lock_path(out_dir).c_str(), flags, 0644); }
}  // namespace

PointMarker PointMarker::now(const std::string& state, const std::string& step, int exit_code) {
  return {state, step, exit_code, utc_now(), host_name(), static_cast<long>(getpid()), slurm_job_from_environment()};
}

std::string point_marker_path(const std::string& out_dir) { return (fs::path(out_dir) / "point.state").string(); }
std::string point_lock_path(const std::string& out_dir) { return (fs::path(out_dir) / "point.lock").string(); }

void write_point_marker(const std::string& out_dir, const PointMarker& m) {
  const std::string path = point_marker_path(out_dir), tmp = path + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream out(tmp);
    out << "state = " << m.state << "\nstep = " << m.step << "\nexit = " << m.exit_code << "\ntime = " << m.time
        << "\nhost = " << m.host << "\npid = " << m.pid << '\n';
    for (const auto& [k, v] : m.job.provenance()) out << k << " = " << v << '\n';
    if (!out.flush()) throw IoError(tmp + ": cannot be written");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot rename " + tmp + " onto it (" + std::strerror(errno) + ")");
  }
}

std::optional<PointMarker> read_point_marker(const std::string& out_dir) {
  std::ifstream in(point_marker_path(out_dir));
  if (!in) return std::nullopt;
  std::map<std::string, std::string> kv;
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 3);
  }
  if (!kv.count("state")) return std::nullopt;
  PointMarker m;
  m.state = kv["state"];
  m.step = kv["step"];
  m.time = kv["time"];
  m.host = kv["host"];
  try {
    m.exit_code = kv.count("exit") ? std::stoi(kv["exit"]) : 0;
    m.pid = kv.count("pid") ? std::stol(kv["pid"]) : 0;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  m.job = {kv["slurm.job_id"], kv["slurm.array_job_id"], kv["slurm.array_task_id"]};
  return m;
}

std::optional<PointLock> PointLock::take(const std::string& out_dir) {
  // Not close-on-exec: the point's `hopperflow run` and `analyze` inherit the lock, so that it
  // stays held while any of them lives, even when the runner itself is killed.
  const int fd = open_lock(out_dir, O_RDWR | O_CREAT);
  if (fd < 0) throw IoError(point_lock_path(out_dir) + ": cannot be created (" + std::strerror(errno) + ")");
  // A --status probing the lock holds it for an instant: try again for a second before
  // concluding another runner has it.
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return PointLock(fd);
    if (errno != EWOULDBLOCK) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw IoError(point_lock_path(out_dir) + ": cannot be locked (" + why +
                    "); the sweep's output folder must be on a file system with flock locks");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::close(fd);
  return std::nullopt;
}

PointLock::PointLock(PointLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

PointLock::~PointLock() {
  if (fd_ >= 0) ::close(fd_);
}

bool point_lock_held(const std::string& out_dir) {
  const int fd = open_lock(out_dir, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

}  // namespace hf
