// texgraph's own logger and the routing of its messages into an embedding application's logger.
#include "texgraph/log.h"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/dist_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <mutex>

#include "logger.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
class CallbackSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  explicit CallbackSink(LogCallback cb) : cb_(std::move(cb)) {}

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    LogLevel level = msg.level >= spdlog::level::err    ? LogLevel::Error
                     : msg.level == spdlog::level::warn ? LogLevel::Warning
                     : msg.level == spdlog::level::info ? LogLevel::Info
                                                        : LogLevel::Debug;
    cb_(level, std::string(msg.payload.data(), msg.payload.size()));
  }
  void flush_() override {}

 private:
  LogCallback cb_;
};

std::shared_ptr<spdlog::sinks::sink> stderr_sink() {
  auto sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  sink->set_pattern("texgraph: %l: %v");
  return sink;
}

// The logger is not in spdlog's registry: spdlog::set_level, set_pattern or drop_all by the host do not
// reach it, and a host logger named "texgraph" does not clash with it. Its one sink forwards to the
// current destination, swapped under the dist_sink's lock.
struct Logging {
  std::shared_ptr<spdlog::sinks::dist_sink_mt> destination = std::make_shared<spdlog::sinks::dist_sink_mt>();
  spdlog::logger logger{"texgraph", destination};
  Logging() {
    destination->set_sinks({stderr_sink()});
    logger.set_level(spdlog::level::info);
  }
};
Logging& logging() {
  static Logging l;
  return l;
}
}  // namespace

spdlog::logger& logger() { return logging().logger; }

void set_log_callback(LogCallback callback) {
  auto& l = logging();
  if (callback)
    l.destination->set_sinks({std::make_shared<CallbackSink>(std::move(callback))});
  else
    l.destination->set_sinks({stderr_sink()});
}

void set_log_level(LogLevel level) {
  logging().logger.set_level(level == LogLevel::Error     ? spdlog::level::err
                             : level == LogLevel::Warning ? spdlog::level::warn
                             : level == LogLevel::Info    ? spdlog::level::info
                                                          : spdlog::level::debug);
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
