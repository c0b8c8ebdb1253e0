#pragma once
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace hf::app {

// One status line for a long stage: stage, simulated time / total, steps per second, grains
// left, a stage's own detail, ETA. A stage whose total is only a limit (the fill, which ends once
// it has settled, at most at fill.max_time) says so, and its ETA is a bound. On a terminal the
// line is redrawn in place (\r) at most 4 times a second; when the stream is not a terminal
// (a log file), a plain line is written every 30 s instead.
// The fill's detail: "KE/grain 0.0584 (settled below 0.001)".
std::string settling_detail(double ke_per_grain, double ke_threshold);

class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  // Writes to stderr, redrawing in place iff stderr is a terminal.
  Progress(std::string stage, double total_time, bool total_is_limit = false);
  // For tests and other streams: `tty` chooses the redraw style; `prefix` starts each line
  // (run.log's lines start with "progress: ", which `hopperflow sweep --status` looks for).
  Progress(std::string stage, double total_time, std::ostream& out, bool tty, std::string prefix = "",
           bool total_is_limit = false);

  // Cheap when called every step: returns at once unless a redraw is due. `detail` (e.g. the
  // fill's kinetic energy) is shown after the grains.
  void update(double sim_time, std::uint64_t steps_done, std::size_t grains_left, std::string detail = {});
  void finish();  // final line (with a newline on a terminal); idempotent

  // The text of the line for the given state and wall-clock seconds since the start. The rate
  // and ETA count from the simulated time of the first update, so that a resumed stage (which
  // starts at its checkpoint's time, not at 0) gets its ETA from what this process simulated.
  std::string line(double sim_time, std::uint64_t steps_done, std::size_t grains_left, double wall_seconds) const;

 private:
  std::string stage_;
  std::string prefix_;
  double total_;
  bool total_is_limit_;
  std::string detail_;
  std::ostream& out_;
  bool tty_;
  Clock::time_point start_, last_draw_;
  bool drawn_ = false, finished_ = false;
  std::size_t last_width_ = 0;
  double sim_ = 0, start_sim_ = 0;
  bool started_ = false;
  std::uint64_t steps_ = 0;
  std::size_t grains_ = 0;
  void draw(double wall_seconds);
};

}  // namespace hf::app
