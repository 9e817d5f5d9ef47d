// Routing texgraph's log messages into an embedding application's logger.
#include "texgraph/log.h"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <mutex>

namespace texgraph {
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
}  // namespace

void set_log_callback(LogCallback callback) {
  // The logger in place before any callback (stderr), restored by nullptr.
  static const std::shared_ptr<spdlog::logger> original = spdlog::default_logger();
  auto logger = callback ? std::make_shared<spdlog::logger>(
                               "texgraph", std::make_shared<CallbackSink>(std::move(callback)))
                         : original;
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::debug);
}

void set_log_level(LogLevel level) {
  spdlog::set_level(level == LogLevel::Error     ? spdlog::level::err
                    : level == LogLevel::Warning ? spdlog::level::warn
                    : level == LogLevel::Info    ? spdlog::level::info
                                                 : spdlog::level::debug);
}

}  // namespace texgraph
