#pragma once
// `hopperflow` as a child process, for the tests that stop real runs.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

// `hopperflow ARGS --quiet`, waited for; its exit code, or -1 if it did not exit. A failing
// child's messages go to the test's log, so a failure seen only on CI says why.
inline int run_binary(const std::vector<std::string>& args) {
  const std::string messages =
      (std::filesystem::temp_directory_path() / ("hf_child_" + std::to_string(::getpid()) + ".txt")).string();
  std::string cmd = HOPPERFLOW_BINARY;
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " --quiet > '" + messages + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  const int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  if (code != 0) {
    std::ifstream in(messages);
    std::cerr << "[" << cmd << "] exited " << code << ":\n" << in.rdbuf() << '\n';
  }
  std::filesystem::remove(messages);
  return code;
}

// `hopperflow ARGS` as a child process, not waited for; -1 if it did not start.
inline pid_t spawn_hopperflow(std::vector<std::string> args) {
  args.insert(args.begin(), HOPPERFLOW_BINARY);
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  // Its messages (the interruption's warnings, a sweep's commands) would interleave with the
  // test's output.
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, HOPPERFLOW_BINARY, &quiet, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&quiet);
  return rc == 0 ? pid : -1;
}

// `hopperflow run ARGS --quiet` as a child process, not waited for; -1 if it did not start.
inline pid_t spawn_run(std::vector<std::string> args) {
  args.insert(args.begin(), "run");
  args.push_back("--quiet");
  return spawn_hopperflow(std::move(args));
}

// Polls until every one of `files` exists (true) or the child has exited (false, its status in
// `status`).
inline bool wait_for_files_while_running(pid_t pid, const std::vector<std::filesystem::path>& files, int& status) {
  for (;;) {
    if (std::all_of(files.begin(), files.end(), [](const auto& f) { return std::filesystem::exists(f); })) return true;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

// `hopperflow run ARGS` as a child, returned once `file` exists; -1 if it did not start
// (`status` -1) or ended before that (`status` its wait status).
inline pid_t spawn_run_until_file(std::vector<std::string> args, const std::filesystem::path& file, int& status) {
  status = -1;
  const pid_t pid = spawn_run(std::move(args));
  if (pid < 0) return -1;
  return wait_for_files_while_running(pid, {file}, status) ? pid : -1;
}
