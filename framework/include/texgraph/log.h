#pragma once
// Where texgraph's messages go: its own logger, to stderr ("texgraph: warning: ...") by default, or to an
// embedding application's callback. Only texgraph's messages are affected: spdlog's default logger and
// the host's own loggers, sinks and levels are left as the host set them.
#include <functional>
#include <string>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

enum class LogLevel { Debug, Info, Warning, Error };
using LogCallback = std::function<void(LogLevel, const std::string&)>;

// Routes texgraph's messages to `callback` (nullptr restores stderr). Safe against concurrent logging;
// the callback is called from the thread that logs (often a worker thread), one message at a time.
void set_log_callback(LogCallback callback);
// The lowest level texgraph passes on (default Info).
void set_log_level(LogLevel level);

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
