#include "sweep/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

namespace hf {

namespace {
volatile sig_atomic_t g_stop = 0;
volatile sig_atomic_t g_child = 0;

extern "C" void on_stop_signal(int sig) {
  g_stop = 1;
  if (g_child > 0) kill(static_cast<pid_t>(g_child), sig);
}

// Forks and execs; `setup` runs in the child before exec (redirections). -1 when fork fails.
template <class Setup>
pid_t start(const std::vector<std::string>& args, Setup setup) {
  const pid_t pid = fork();
  if (pid == 0) {
    setup();
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  if (pid > 0) {
    g_child = pid;
    // A signal between fork and the line above was not passed on.
    if (g_stop) kill(pid, SIGTERM);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 127;
  g_child = 0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
}  // namespace

void pass_stop_signals_to_children() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR and goes on waiting
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop != 0; }

int run_child(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = start(args, [&] {
    if (log.empty()) return;
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) _exit(127);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    ::close(fd);
  });
  return pid < 0 ? 127 : wait_for(pid);
}

CapturedChild run_captured(const std::vector<std::string>& args) {
  int out[2], err[2];
  if (pipe2(out, O_CLOEXEC) != 0) return {127, "", "pipe failed"};
  if (pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]), ::close(out[1]);
    return {127, "", "pipe failed"};
  }
  const pid_t pid = start(args, [&] {
    dup2(out[1], STDOUT_FILENO);
    dup2(err[1], STDERR_FILENO);
  });
  ::close(out[1]), ::close(err[1]);
  CapturedChild r;
  // Both pipes at once: a child blocked on a full stderr would never close stdout.
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  std::string* text[2] = {&r.out, &r.err};
  int open_pipes = pid < 0 ? 0 : 2;
  while (open_pipes > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[4096];
      const ssize_t n = ::read(fds[k].fd, buf, sizeof buf);
      if (n > 0) {
        text[k]->append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        fds[k].fd = -1;
        --open_pipes;
      }
    }
  }
  ::close(out[0]), ::close(err[0]);
  r.exit_code = pid < 0 ? 127 : wait_for(pid);
  if (r.exit_code == 127 && r.err.empty()) r.err = args.at(0) + ": cannot be started (not installed, or not on PATH)";
  return r;
}

}  // namespace hf
