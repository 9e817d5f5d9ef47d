// Log routing: the framework's messages reach the host's callback, and nullptr restores stderr.
#include <gtest/gtest.h>

#include <mutex>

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

}  // namespace
