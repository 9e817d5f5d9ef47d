// graphrun processes killed or interrupted midway, and several at once on one cache folder: the next
// run is correct and the cache folder never holds a corrupt entry.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include "support.h"
#include "texgraph/cache.h"
#include "texgraph/json.h"

namespace {

using namespace tgtest;

// util.sleep nodes in a chain (s0 adds 1, s1 adds 2, ...), then w writes out/result.txt.
// Result by hand: 1 + 2 + ... + 6 = 21. s0 takes `first_ms`, the others 80 ms each.
json long_chain(int first_ms = 80) {
  json nodes = json::object();
  for (int i = 0; i < 6; ++i) {
    json n = {{"type", "util.sleep"}, {"params", {{"ms", i == 0 ? first_ms : 80}, {"add", i + 1}}}};
    if (i > 0) n["inputs"] = {{"in", id("s", i - 1)}};
    nodes[id("s", i)] = n;
  }
  nodes["w"] = {
      {"type", "util.write_number"}, {"inputs", {{"in", "s5"}}}, {"params", {{"path", "result.txt"}}}};
  return graph_doc(nodes);
}

std::vector<std::string> args_for(const fs::path& graph, const fs::path& out, const fs::path& cache) {
  return {graph.string(), "--out", out.string(), "--cache", cache.string(), "-q"};
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

// A write of a cache entry is under way: its hidden temporary file exists.
bool entry_being_written(const fs::path& cache) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(cache, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->path().filename().string().rfind(".", 0) == 0) return true;
  return false;
}

struct Interruption {
  int signal, after_ms;
  bool from_start;  // count from process start (it may still be loading) instead of from s0's progress
};

// Runs the chain, interrupts it as told, and checks the cache and the next run.
void interrupt_and_rerun(const Interruption& c) {
  TempDir dir;
  // s0 runs 600 ms; graphrun reports its progress after 0.5 s, so "s0:" on stderr means the chain has
  // started. 0 ms after that is still in s0, 200 ms is in s1 or s2 (each later node takes 80 ms).
  write_text(dir / "g.json", long_chain(600).dump());
  auto out = dir / "out", cache = dir / "cache";
  {
    Child child({(dir / "g.json").string(), "--out", out.string(), "--cache", cache.string()}, dir.path());
    if (!c.from_start) {
      ASSERT_TRUE(child.wait_for_stderr("s0:", std::chrono::seconds(20))) << child.err_so_far();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(c.after_ms));
    child.send(c.signal);
    auto r = child.wait();
    if (c.signal == SIGKILL) {
      EXPECT_EQ(r.signal, SIGKILL) << r.err;
    } else if (c.from_start) {
      // Possibly still loading, before graphrun handles signals: the default action (a shell shows 130).
      EXPECT_TRUE(r.exit_code == 130 || r.signal == SIGINT) << "exit " << r.exit_code << "\n" << r.err;
    } else {
      EXPECT_EQ(r.exit_code, 130) << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(out / "result.txt"));  // the chain never got that far
  EXPECT_TRUE(broken_cache_entries(cache).empty()) << ::testing::PrintToString(broken_cache_entries(cache));
  auto again = graphrun(args_for(dir / "g.json", out, cache), dir.path());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_text(out / "result.txt"), "21\n");
  EXPECT_TRUE(broken_cache_entries(cache).empty());
}

TEST(Robustness, KilledRunLeavesACorrectCache) {
  for (int after_ms : {0, 200}) {
    SCOPED_TRACE("SIGKILL " + std::to_string(after_ms) + " ms after s0's progress");
    interrupt_and_rerun({SIGKILL, after_ms, false});
  }
  SCOPED_TRACE("SIGKILL 300 ms after start");
  interrupt_and_rerun({SIGKILL, 300, true});
}

TEST(Robustness, InterruptedRunLeavesACorrectCache) {
  {
    SCOPED_TRACE("SIGINT 200 ms after s0's progress");
    interrupt_and_rerun({SIGINT, 200, false});
  }
  SCOPED_TRACE("SIGINT 300 ms after start");
  interrupt_and_rerun({SIGINT, 300, true});
}

// Four 16 MiB images: kill while their cache entries are being written.
TEST(Robustness, KilledWhileWritingLargeEntriesLeavesNoCorruptEntry) {
  TempDir dir;
  json nodes = json::object();
  for (int i = 0; i < 4; ++i)
    nodes[id("img", i)] = {
        {"type", "util.image"},
        {"params", {{"width", 1024}, {"height", 1024}, {"channels", 4}, {"value", i + 0.5}}}};
  write_text(dir / "g.json", graph_doc(nodes).dump());
  auto cache = dir / "cache";
  int caught = 0;
  for (int extra_ms : {0, 2, 10}) {
    SCOPED_TRACE("SIGKILL " + std::to_string(extra_ms) + " ms into a write");
    Child child(args_for(dir / "g.json", dir / "out", cache), dir.path());
    bool writing = wait_until([&] { return entry_being_written(cache); }, std::chrono::seconds(20));
    caught += writing;
    std::this_thread::sleep_for(std::chrono::milliseconds(extra_ms));
    child.send(SIGKILL);
    child.wait();
    EXPECT_TRUE(broken_cache_entries(cache).empty()) << ::testing::PrintToString(broken_cache_entries(cache));
  }
  EXPECT_GT(caught, 0) << "no kill landed during a write";
  // Whatever survived is served correctly; the rest is computed.
  texgraph::CacheOptions o;
  o.disk_dir = cache;
  texgraph::Evaluator ev(o);
  auto r = ev.evaluate(load(graph_doc(nodes), dir.path()).resolve(dir / "out"), {.threads = 2});
  for (int i = 0; i < 4; ++i) {
    auto img = std::dynamic_pointer_cast<const texgraph::Image>(r.value(id("img", i)));
    ASSERT_TRUE(img);
    const auto& px = img->first().pixels;
    ASSERT_EQ(px.size(), 1024u * 1024u * 4u);
    EXPECT_EQ(px.front(), float(i + 0.5));
    EXPECT_EQ(px.back(), float(i + 0.5));
  }
}

TEST(Robustness, TwoProcessesOnOneCacheFolder) {
  TempDir dir;
  write_text(dir / "g.json", long_chain().dump());
  auto cache = dir / "cache";
  Child a(args_for(dir / "g.json", dir / "out-a", cache), dir.path());
  Child b(args_for(dir / "g.json", dir / "out-b", cache), dir.path());
  auto ra = a.wait();
  auto rb = b.wait();
  EXPECT_EQ(ra.exit_code, 0) << ra.err;
  EXPECT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_EQ(read_text(dir / "out-a" / "result.txt"), "21\n");
  EXPECT_EQ(read_text(dir / "out-b" / "result.txt"), "21\n");
  EXPECT_TRUE(broken_cache_entries(cache).empty());
  // And the folder serves both later: nothing left to compute.
  auto stats = dir / "stats.json";
  auto args = args_for(dir / "g.json", dir / "out-a", cache);
  args.insert(args.end(), {"--stats-json", stats.string()});
  ASSERT_EQ(graphrun(args, dir.path()).exit_code, 0);
  EXPECT_TRUE(computed_in(stats).empty());
}

TEST(Robustness, ThreadsOptionBoundsConcurrency) {
  TempDir dir;
  write_text(dir / "g.json",
             graph_doc({{"a", {{"type", "util.sleep"}, {"params", {{"ms", 400}, {"add", 1}}}}},
                        {"b", {{"type", "util.sleep"}, {"params", {{"ms", 400}, {"add", 2}}}}},
                        {"sum", {{"type", "math.add"}, {"inputs", {{"values", {"a", "b"}}}}}}})
                 .dump());
  auto total = [&](const std::string& threads) {
    auto stats = dir / ("stats-" + threads + ".json");
    auto r = graphrun({(dir / "g.json").string(), "--out", (dir / "out").string(), "--no-cache", "-q",
                       "--threads", threads, "--stats-json", stats.string()},
                      dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(read_text(stats)).at("total_seconds").get<double>();
  };
  double two = total("2"), one = total("1");
  EXPECT_LT(two, 1.5 * 0.4) << "--threads 2: " << two << " s";
  EXPECT_GE(one, 2 * 0.4 * 0.98) << "--threads 1: " << one << " s";
}

}  // namespace

namespace {

// The pid of a process that has exited (and been reaped): nobody owns its temporaries any more.
pid_t dead_pid() {
  pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

// A SIGKILL between writing a temporary and renaming it leaves ".name.tmp-<pid>-<salt>-<n>.ext" in --out.
// The next run removes those of dead processes and nothing else.
TEST(Robustness, NextRunRemovesTemporariesOfKilledRuns) {
  TempDir dir;
  write_text(dir / "g.json", long_chain(0).dump());
  auto out = dir / "out", cache = dir / "cache";
  fs::create_directories(out / "sub");
  const std::string dead = std::to_string(dead_pid()), alive = std::to_string(::getpid());
  const fs::path orphan = out / (".heatmap.tmp-" + dead + "-123-0.png");
  const fs::path nested_orphan = out / "sub" / (".normal.tmp-" + dead + "-123-7.exr");
  const fs::path in_progress = out / (".heatmap.tmp-" + alive + "-9-0.png");  // a live process writing
  const fs::path users_file = out / ".notes.tmp-draft.txt";                   // not ours: wrong pattern
  const fs::path earlier_output = out / "earlier.png";
  for (const fs::path& f : {orphan, nested_orphan, in_progress, users_file, earlier_output})
    write_text(f, "x");

  auto r = graphrun(args_for(dir / "g.json", out, cache), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(orphan));
  EXPECT_FALSE(fs::exists(nested_orphan));
  EXPECT_TRUE(fs::exists(in_progress));
  EXPECT_TRUE(fs::exists(users_file));
  EXPECT_EQ(read_text(earlier_output), "x");
  EXPECT_EQ(read_text(out / "result.txt"), "21\n");
}

}  // namespace
