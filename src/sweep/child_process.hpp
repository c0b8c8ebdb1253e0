#pragma once
// The sweep's child processes: this binary's `run` and `analyze` for a point, the figures
// script, and Slurm's commands. A point runs in children so that a crash in one point does not
// take the series down.
#include <string>
#include <vector>

namespace hf {

// From now on SIGINT and SIGTERM do not end this process: they are passed on to the child that
// run_child is waiting for (a run then writes a checkpoint and exits 130), and stop_requested()
// says that one came, so that the caller stops after that child instead of dying before it
// could record how the child ended (Slurm sends SIGTERM to every process of a task).
void pass_stop_signals_to_children();
bool stop_requested();

// Runs args (args[0] a path, or a name looked up in PATH) and waits for it: its exit status,
// 128 + the signal that ended it, or 127 when it could not be started. Its stdout and stderr
// are this process's, or appended to the file `log` when one is named.
int run_child(const std::vector<std::string>& args, const std::string& log = "");

struct CapturedChild {
  int exit_code = 0;
  std::string out, err;
};
// Runs args with stdout and stderr captured (for sbatch --parsable and the like).
CapturedChild run_captured(const std::vector<std::string>& args);

}  // namespace hf
