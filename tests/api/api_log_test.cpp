// Log routing: the framework's messages reach the host's callback, and nullptr restores stderr.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <sstream>

#include "api_support.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;

// Overwrites every entry of a disk cache with bytes that cannot pass its checksum.
void corrupt_cache(const std::filesystem::path& dir) {
  for (auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) write_text(e.path(), "not a cache entry, definitely not one");
}

struct Captured {
  std::mutex m;
  std::vector<std::pair<LogLevel, std::string>> messages;
  LogCallback callback() {
    return [this](LogLevel l, const std::string& s) {
      std::lock_guard lock(m);
      messages.emplace_back(l, s);
    };
  }
};

TEST(ApiLog, FrameworkWarningsReachTheHostCallback) {
  TempDir tmp;
  const auto cache_dir = tmp.path() / "cache";
  Graph g = Graph::load_string(
      R"({"texgraph": 1, "nodes": {"wait": {"type": "util.sleep", "params": {"ms": 0}}}})", tmp.path());
  ResolvedGraph resolved = g.resolve(tmp.path() / "out");
  CacheOptions disk;
  disk.disk_dir = cache_dir;
  Evaluator(disk).evaluate(resolved);
  ASSERT_GT(count_files(cache_dir), 0u) << "nothing was cached on disk";
  corrupt_cache(cache_dir);

  Captured captured;
  set_log_callback(captured.callback());
  EvalResult r = Evaluator(disk).evaluate(resolved);  // a fresh evaluator: nothing in memory
  set_log_callback(nullptr);
  EXPECT_EQ(r.computed_count(), 1u) << "the corrupt entry should have been recomputed";
  ASSERT_EQ(captured.messages.size(), 1u);
  EXPECT_EQ(captured.messages[0].first, LogLevel::Warning);
  EXPECT_NE(captured.messages[0].second.find("node 'wait'"), std::string::npos)
      << captured.messages[0].second;

  // After nullptr the callback hears nothing more and the default logger is back. (spdlog's default
  // logger writes to stdout, although log.h says stderr; either counts as restored here.)
  corrupt_cache(cache_dir);
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  Evaluator(disk).evaluate(resolved);
  std::string printed = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
  EXPECT_EQ(captured.messages.size(), 1u);
  EXPECT_NE(printed.find("node 'wait'"), std::string::npos)
      << "the default logger was not restored: '" << printed << "'";
}

// The host's own spdlog setup: a default logger with its own sink and level, untouched by texgraph's
// configuration, and never fed texgraph's messages.
TEST(ApiLog, TheHostsSpdlogDefaultLoggerKeepsItsSinkLevelAndMessages) {
  std::ostringstream host_out;
  auto host =
      std::make_shared<spdlog::logger>("host", std::make_shared<spdlog::sinks::ostream_sink_mt>(host_out));
  host->set_pattern("%l %v");
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(host);
  spdlog::set_level(spdlog::level::info);

  TempDir tmp;
  const auto cache_dir = tmp.path() / "cache";
  Graph g = Graph::load_string(
      R"({"texgraph": 1, "nodes": {"wait": {"type": "util.sleep", "params": {"ms": 0}}}})", tmp.path());
  ResolvedGraph resolved = g.resolve(tmp.path() / "out");
  CacheOptions disk;
  disk.disk_dir = cache_dir;
  Evaluator(disk).evaluate(resolved);

  Captured captured;
  set_log_callback(captured.callback());
  set_log_level(LogLevel::Error);  // texgraph's level only
  spdlog::info("host info 1");
  spdlog::warn("host warning 1");
  spdlog::debug("host debug 1");  // below the host's own level
  EXPECT_EQ(spdlog::default_logger(), host) << "texgraph replaced the host's default logger";
  EXPECT_EQ(spdlog::get_level(), spdlog::level::info);

  corrupt_cache(cache_dir);
  Evaluator(disk).evaluate(resolved);  // a warning from texgraph, below its level: nowhere
  EXPECT_TRUE(captured.messages.empty());
  set_log_level(LogLevel::Warning);
  corrupt_cache(cache_dir);
  Evaluator(disk).evaluate(resolved);  // now to texgraph's callback, not to the host's sink
  ASSERT_EQ(captured.messages.size(), 1u);
  EXPECT_NE(captured.messages[0].second.find("node 'wait'"), std::string::npos);

  set_log_callback(nullptr);  // texgraph back to stderr; still not into the host's logger
  corrupt_cache(cache_dir);
  testing::internal::CaptureStderr();
  Evaluator(disk).evaluate(resolved);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("texgraph: warning: cache entry for node 'wait'"), std::string::npos) << printed;
  set_log_level(LogLevel::Info);

  spdlog::set_default_logger(previous);
  EXPECT_EQ(host_out.str(), "info host info 1\nwarning host warning 1\n")
      << "the host's logger lost its own messages or got texgraph's";
  for (auto& [level, message] : captured.messages)
    EXPECT_EQ(message.find("host"), std::string::npos) << "texgraph's callback got the host's " << message;
}

}  // namespace
