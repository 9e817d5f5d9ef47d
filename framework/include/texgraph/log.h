#pragma once
// Where texgraph's messages go: stderr by default, or an embedding application's logger.
#include <functional>
#include <string>

namespace texgraph {

enum class LogLevel { Debug, Info, Warning, Error };
using LogCallback = std::function<void(LogLevel, const std::string&)>;

// Routes every message to `callback` (nullptr restores stderr). Not thread-safe against concurrent logging.
void set_log_callback(LogCallback callback);
void set_log_level(LogLevel level);

}  // namespace texgraph
