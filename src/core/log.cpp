#include "core/log.hpp"

#include <iostream>
#include <mutex>

namespace hf {
namespace {
std::mutex g_mutex;
LogSink g_sink = [](LogLevel level, const std::string& m) {
  if (level >= LogLevel::Warning) std::cerr << (level == LogLevel::Error ? "error: " : "warning: ") << m << '\n';
};
}  // namespace

void set_log_sink(LogSink sink) {
  std::lock_guard lock(g_mutex);
  g_sink = std::move(sink);
}

void log(LogLevel level, const std::string& message) {
  std::lock_guard lock(g_mutex);
  if (g_sink) g_sink(level, message);
}
}  // namespace hf
