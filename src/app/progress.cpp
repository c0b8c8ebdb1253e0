#include "app/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace hf::app {
namespace {
constexpr double kTtyPeriod = 0.25;  // s between redraws on a terminal
constexpr double kLogPeriod = 30.0;  // s between lines in a log

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}
}  // namespace

std::string settling_detail(double ke_per_grain, double ke_threshold) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "KE/grain %.3g (settled below %.3g)", ke_per_grain, ke_threshold);
  return buf;
}

Progress::Progress(std::string stage, double total_time, bool total_is_limit)
    : Progress(std::move(stage), total_time, std::cerr, isatty(2), "", total_is_limit) {}

Progress::Progress(std::string stage, double total_time, std::ostream& out, bool tty, std::string prefix,
                   bool total_is_limit)
    : stage_(std::move(stage)),
      prefix_(std::move(prefix)),
      total_(total_time),
      total_is_limit_(total_is_limit),
      out_(out),
      tty_(tty),
      start_(Clock::now()),
      last_draw_(start_) {}

std::string Progress::line(double sim_time, std::uint64_t steps, std::size_t grains, double wall) const {
  // Rates over less than a tenth of a second say nothing yet.
  const bool measured = wall >= 0.1;
  char rate[32] = "--";
  if (measured) std::snprintf(rate, sizeof rate, "%.0f", steps / wall);
  // ETA from the simulated-time rate so far: the step count of a stage is not known ahead.
  const double simulated = sim_time - start_sim_;
  const double eta = measured && simulated > 0 ? (total_ - sim_time) * wall / simulated : NAN;
  char at[64];
  if (total_is_limit_)  // a percentage of a limit would read as how far the stage is
    std::snprintf(at, sizeof at, "t = %.4g (at most %.4g)", sim_time, total_);
  else
    std::snprintf(at, sizeof at, "t = %.4g / %.4g (%3.0f%%)", sim_time, total_,
                  total_ > 0 ? 100.0 * std::min(1.0, std::max(0.0, sim_time / total_)) : 100.0);
  char buf[384];
  std::snprintf(buf, sizeof buf, "%s  %s  %s steps/s  %zu grains%s%s  ETA %s%s", stage_.c_str(), at, rate, grains,
                detail_.empty() ? "" : "  ", detail_.c_str(), total_is_limit_ && std::isfinite(eta) ? "at most " : "",
                duration_text(eta).c_str());
  return buf;
}

void Progress::draw(double wall) {
  const std::string text = line(sim_, steps_, grains_, wall);
  if (tty_) {
    // Pad over the remains of a longer previous line.
    out_ << '\r' << text << std::string(last_width_ > text.size() ? last_width_ - text.size() : 0, ' ') << std::flush;
    last_width_ = text.size();
  } else {
    out_ << prefix_ << text << '\n' << std::flush;
  }
  drawn_ = true;
}

void Progress::update(double sim_time, std::uint64_t steps_done, std::size_t grains_left, std::string detail) {
  if (!started_) start_sim_ = sim_time;
  started_ = true;
  detail_ = std::move(detail);
  sim_ = sim_time;
  steps_ = steps_done;
  grains_ = grains_left;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (drawn_ && since < (tty_ ? kTtyPeriod : kLogPeriod)) return;  // the first update always draws
  last_draw_ = now;
  draw(std::chrono::duration<double>(now - start_).count());
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  draw(std::chrono::duration<double>(Clock::now() - start_).count());
  if (tty_) out_ << '\n' << std::flush;
}

}  // namespace hf::app
