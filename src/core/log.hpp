#pragma once
#include <functional>
#include <string>

namespace hf {

// Library code never prints: it reports through this one logger, and the
// command line decides where messages go (terminal, log file, nowhere).
enum class LogLevel { Debug, Info, Warning, Error };
using LogSink = std::function<void(LogLevel, const std::string&)>;

void set_log_sink(LogSink sink);  // default: warnings and errors to stderr
void log(LogLevel level, const std::string& message);
inline void log_info(const std::string& m) { log(LogLevel::Info, m); }
inline void log_warning(const std::string& m) { log(LogLevel::Warning, m); }

}  // namespace hf
