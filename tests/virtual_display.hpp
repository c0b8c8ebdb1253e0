#pragma once
// One Xvfb server for this test process, started on first use and stopped when the process
// ends. pvpython under `xvfb-run -a` raced other test processes for display numbers and, on a
// loaded machine, was turned away ("bad X server connection"): the test then skipped. Here the
// server is up (its socket exists) before anything uses it, and stays up between clients.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

extern char** environ;

class VirtualDisplay {
 public:
  static const VirtualDisplay& instance() {
    static const VirtualDisplay display;
    return display;
  }
  bool ok() const { return pid_ > 0; }
  const std::string& name() const { return name_; }  // ":N", for DISPLAY
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;
  ~VirtualDisplay() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
  }

 private:
  pid_t pid_ = -1;
  std::string name_;

  VirtualDisplay() {
    namespace fs = std::filesystem;
    const int first = 200 + ::getpid() % 700;
    for (int n = first; n < first + 40 && pid_ <= 0; ++n) {
      if (fs::exists("/tmp/.X" + std::to_string(n) + "-lock") || fs::exists("/tmp/.X11-unix/X" + std::to_string(n)))
        continue;
      const std::string display = ":" + std::to_string(n);
      // -noreset: by default the server resets when its last client leaves, and the next pvpython,
      // arriving during the reset, is refused ("bad X server connection").
      std::string args[] = {"Xvfb", display, "-screen", "0", "1280x1024x24", "-nolisten", "tcp", "-noreset"};
      char* argv[] = {args[0].data(), args[1].data(), args[2].data(), args[3].data(),
                      args[4].data(), args[5].data(), args[6].data(), args[7].data(), nullptr};
      posix_spawn_file_actions_t quiet;
      posix_spawn_file_actions_init(&quiet);
      posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
      posix_spawn_file_actions_addopen(&quiet, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
      pid_t pid = -1;
      const int rc = posix_spawnp(&pid, "Xvfb", &quiet, nullptr, argv, environ);
      posix_spawn_file_actions_destroy(&quiet);
      if (rc != 0) return;  // no Xvfb
      // Up once its socket exists; gone at once when another server took the number first.
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      while (std::chrono::steady_clock::now() < deadline) {
        if (::waitpid(pid, nullptr, WNOHANG) == pid) {
          pid = -1;
          break;
        }
        if (fs::exists("/tmp/.X11-unix/X" + std::to_string(n))) {
          pid_ = pid;
          name_ = display;
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      if (pid > 0 && pid_ != pid) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
      }
    }
  }
};
