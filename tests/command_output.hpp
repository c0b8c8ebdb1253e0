#pragma once
// A shell command's exit code and its output (stdout and stderr together), for the tests that
// drive `hopperflow sweep` and Slurm's commands.
#include <sys/wait.h>

#include <cstdio>
#include <string>
#include <vector>

struct CommandOutput {
  int code = -1;  // exit code, or -1 when it did not exit
  std::string out;
};

inline CommandOutput command_output(const std::string& cmd) {
  CommandOutput r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The command line of `hopperflow` with these arguments, each quoted for the shell.
inline std::string hopperflow_command(const std::vector<std::string>& args) {
  std::string cmd = HOPPERFLOW_BINARY;
  for (const auto& a : args) cmd += " '" + a + "'";
  return cmd;
}
