// The cache in one process: Merkle keys, memory and disk levels, corrupt entries, input files,
// file-writing nodes and the byte budgets.
#include "texgraph/cache.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <thread>

#include "support.h"
#include "texgraph/json.h"

namespace {

using namespace tgtest;
using texgraph::Cache;
using texgraph::CacheOptions;
using texgraph::Evaluator;

CacheOptions disk_in(const fs::path& dir) {
  CacheOptions o;
  o.use_disk = true;
  o.disk_dir = dir;
  return o;
}

// a -> b -> d <- c, and e on its own; outputs d and e. Values by hand: a=1, b=3, c=3, d=6, e=7.
json diamond(double a = 1, double b = 2) {
  return graph_doc({{"a", {{"type", "math.add"}, {"params", {{"offset", a}}}}},
                    {"b", {{"type", "math.add"}, {"inputs", {{"values", "a"}}}, {"params", {{"offset", b}}}}},
                    {"c", {{"type", "math.add"}, {"params", {{"offset", 3}}}}},
                    {"d", {{"type", "math.add"}, {"inputs", {{"values", {"b", "c"}}}}}},
                    {"e", {{"type", "const.number"}, {"params", {{"value", 7}}}}}},
                   {"d", "e"});
}

using Ids = std::vector<std::string>;

TEST(Cache, SecondEvaluationIsAllHits) {
  TempDir dir;
  Evaluator ev({.use_disk = false});
  auto rg = load(diamond(), dir.path()).resolve(dir / "out");
  auto first = ev.evaluate(rg);
  EXPECT_EQ(computed_ids(first), (Ids{"a", "b", "c", "d", "e"}));
  auto second = ev.evaluate(rg);
  EXPECT_EQ(second.computed_count(), 0u);
  EXPECT_EQ(number(second, "d"), 6.0);
  EXPECT_EQ(number(second, "e"), 7.0);
  EXPECT_EQ(stats_of(second, "d")->source, "memory");
  EXPECT_EQ(stats_of(second, "a")->source, "skipped");  // not needed: its consumer was a hit
}

TEST(Cache, ParamChangeRecomputesOnlyThatNodeAndDownstream) {
  TempDir dir;
  Evaluator ev({.use_disk = false});
  ev.evaluate(load(diamond(), dir.path()).resolve(dir / "out"));

  auto changed_b = ev.evaluate(load(diamond(1, 5), dir.path()).resolve(dir / "out"));
  EXPECT_EQ(computed_ids(changed_b), (Ids{"b", "d"}));
  EXPECT_EQ(number(changed_b, "d"), 1 + 5 + 3.0);
  EXPECT_EQ(stats_of(changed_b, "a")->source, "memory");
  EXPECT_EQ(stats_of(changed_b, "c")->source, "memory");
}

TEST(Cache, UpstreamParamInvalidatesExactlyItsDependents) {
  TempDir dir;
  Evaluator ev({.use_disk = false});
  ev.evaluate(load(diamond(), dir.path()).resolve(dir / "out"));
  auto changed_a = ev.evaluate(load(diamond(10, 2), dir.path()).resolve(dir / "out"));
  EXPECT_EQ(computed_ids(changed_a), (Ids{"a", "b", "d"}));
  EXPECT_EQ(number(changed_a, "d"), 10 + 2 + 3.0);
  // Back to the first params: every key is one seen before.
  auto back = ev.evaluate(load(diamond(), dir.path()).resolve(dir / "out"));
  EXPECT_EQ(back.computed_count(), 0u);
  EXPECT_EQ(number(back, "d"), 6.0);
}

TEST(Cache, SetChangesTheKeyLikeAnEditedFile) {
  TempDir dir;
  Evaluator ev({.use_disk = false});
  auto g = load(diamond(), dir.path());
  ev.evaluate(g.resolve(dir / "out"));
  g.set("c.offset", 4);
  auto r = ev.evaluate(g.resolve(dir / "out"));
  EXPECT_EQ(computed_ids(r), (Ids{"c", "d"}));
  EXPECT_EQ(number(r, "d"), 7.0);
}

TEST(Cache, NodeIdIsNotPartOfTheKey) {
  TempDir dir;
  // Renaming a node changes nothing it computes.
  Evaluator ev({.use_disk = false});
  ev.evaluate(
      load(graph_doc({{"x", {{"type", "util.sleep"}, {"params", {{"ms", 0}, {"add", 9}}}}}}), dir.path())
          .resolve(dir / "out"));
  auto r = ev.evaluate(
      load(graph_doc({{"y", {{"type", "util.sleep"}, {"params", {{"ms", 0}, {"add", 9}}}}}}), dir.path())
          .resolve(dir / "out"));
  EXPECT_EQ(r.computed_count(), 0u);
  EXPECT_EQ(number(r, "y"), 9.0);
}

// s1 -> s2 -> s3 of util.sleep (disk-cached); s3 = 1 + 2 + 3.
json sleep_chain(int ms = 0) {
  return graph_doc(
      {{"s1", {{"type", "util.sleep"}, {"params", {{"ms", ms}, {"add", 1}}}}},
       {"s2", {{"type", "util.sleep"}, {"inputs", {{"in", "s1"}}}, {"params", {{"ms", ms}, {"add", 2}}}}},
       {"s3", {{"type", "util.sleep"}, {"inputs", {{"in", "s2"}}}, {"params", {{"ms", ms}, {"add", 3}}}}}});
}

TEST(Cache, DiskCacheServesANewEvaluator) {
  TempDir dir;
  auto rg = load(sleep_chain(), dir.path()).resolve(dir / "out");
  {
    Evaluator ev(disk_in(dir / "cache"));
    EXPECT_EQ(ev.evaluate(rg).computed_count(), 3u);
  }
  EXPECT_EQ(cache_entries(dir / "cache").size(), 3u);
  Evaluator ev(disk_in(dir / "cache"));
  auto r = ev.evaluate(rg);
  EXPECT_EQ(r.computed_count(), 0u);
  EXPECT_EQ(number(r, "s3"), 6.0);
  EXPECT_EQ(stats_of(r, "s3")->source, "disk");
  EXPECT_EQ(stats_of(r, "s1")->source, "skipped");
}

TEST(Cache, MemoryOnlyNodesDoNotReachTheDisk) {
  TempDir dir;
  Evaluator ev(disk_in(dir / "cache"));
  ev.evaluate(load(diamond(), dir.path()).resolve(dir / "out"));
  EXPECT_TRUE(cache_entries(dir / "cache").empty());
}

// Damages the single entry of a one-node graph in different ways; each time the node is recomputed
// with the right value and the entry is whole again.
TEST(Cache, CorruptDiskEntryIsRecomputedNotTrusted) {
  TempDir dir;
  auto rg =
      load(graph_doc({{"s", {{"type", "util.sleep"}, {"params", {{"ms", 0}, {"add", 4}}}}}}), dir.path())
          .resolve(dir / "out");
  Evaluator(disk_in(dir / "cache")).evaluate(rg);
  auto entries = cache_entries(dir / "cache");
  ASSERT_EQ(entries.size(), 1u);
  const fs::path entry = entries[0];

  struct Damage {
    const char* name;
    std::function<void(std::string&)> apply;
  };
  std::vector<Damage> damages{
      {"flip a payload byte", [](std::string& b) { b.back() = char(b.back() ^ 0x5a); }},
      {"flip a header byte", [](std::string& b) { b[0] = char(b[0] ^ 0x01); }},
      {"flip a checksum byte", [](std::string& b) { b[b.size() - 9] = char(b[b.size() - 9] ^ 0x80); }},
      {"truncate to half", [](std::string& b) { b.resize(b.size() / 2); }},
      {"truncate to nothing", [](std::string& b) { b.clear(); }},
      {"append a byte", [](std::string& b) { b.push_back('x'); }},
  };
  for (auto& d : damages) {
    SCOPED_TRACE(d.name);
    std::string bytes = read_text(entry);
    ASSERT_FALSE(bytes.empty());
    d.apply(bytes);
    write_text(entry, bytes);
    Evaluator ev(disk_in(dir / "cache"));
    auto r = ev.evaluate(rg);
    EXPECT_EQ(r.computed_count(), 1u);
    EXPECT_EQ(number(r, "s"), 4.0);
    EXPECT_TRUE(broken_cache_entries(dir / "cache").empty());
    EXPECT_EQ(cache_entries(dir / "cache"), std::vector<fs::path>{entry});
  }
}

TEST(Cache, CorruptUpstreamEntryIsRecomputedWhenNeeded) {
  TempDir dir;
  auto g = load(sleep_chain(), dir.path());
  Evaluator(disk_in(dir / "cache")).evaluate(g.resolve(dir / "out"));
  // Damage every entry, then change s3 only: s2's entry is needed and damaged, s1's too in turn.
  for (auto& e : cache_entries(dir / "cache")) {
    std::string b = read_text(e);
    b.back() = char(b.back() ^ 0x11);
    write_text(e, b);
  }
  g.set("s3.add", 30);
  Evaluator ev(disk_in(dir / "cache"));
  auto r = ev.evaluate(g.resolve(dir / "out"));
  EXPECT_EQ(number(r, "s3"), 1 + 2 + 30.0);
  EXPECT_EQ(computed_ids(r), (Ids{"s1", "s2", "s3"}));
  // Only the entry of the old s3 (not needed by this run) is still damaged.
  EXPECT_EQ(broken_cache_entries(dir / "cache").size(), 1u);
}

TEST(Cache, DiskRoundTripOfAnImage) {
  TempDir dir;
  Cache cache(disk_in(dir / "cache"));
  texgraph::ImageBuffer b(7, 5, 3);
  for (size_t i = 0; i < b.pixels.size(); ++i) b.pixels[i] = float(i) * 0.25f - 3.f;
  texgraph::Image img(b, texgraph::ImageRole::Color);
  texgraph::Hash128 key{0x1234, 0x5678};
  ASSERT_TRUE(cache.disk_store(key, img));
  EXPECT_TRUE(cache.disk_contains(key));
  auto back = std::dynamic_pointer_cast<const texgraph::Image>(cache.disk_load(key));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->role, texgraph::ImageRole::Color);
  ASSERT_EQ(back->tiles.size(), 1u);
  EXPECT_TRUE(back->first().same_shape(b));
  EXPECT_EQ(back->first().pixels, b.pixels);
}

TEST(Cache, DiskLoadReportsAndRemovesACorruptEntry) {
  TempDir dir;
  Cache cache(disk_in(dir / "cache"));
  texgraph::Hash128 key{1, 2};
  ASSERT_TRUE(cache.disk_store(key, texgraph::Number(2.5)));
  std::string b = read_text(cache.entry_path(key));
  b[b.size() - 3] = char(b[b.size() - 3] ^ 0x40);
  write_text(cache.entry_path(key), b);
  std::string problem;
  EXPECT_EQ(cache.disk_load(key, &problem), nullptr);
  EXPECT_NE(problem.find("checksum"), std::string::npos) << problem;
  EXPECT_FALSE(fs::exists(cache.entry_path(key)));
  EXPECT_EQ(cache.disk_load(key, &problem), nullptr);  // now simply absent
}

TEST(Cache, InputFileContentIsPartOfTheKey) {
  TempDir dir;
  write_text(dir / "n.txt", "1.5\n");
  auto g =
      load(graph_doc({{"r", {{"type", "util.read_number"}, {"params", {{"path", "n.txt"}}}}}}), dir.path());
  Evaluator ev(disk_in(dir / "cache"));
  auto first = ev.evaluate(g.resolve(dir / "out"));
  EXPECT_EQ(number(first, "r"), 1.5);
  EXPECT_EQ(ev.evaluate(g.resolve(dir / "out")).computed_count(), 0u);
  // Same size, new content. Files are told apart by size and modification time, so the edit must
  // land on a later tick of the file clock (coarse, about 4 ms, on kernels without multigrain stamps).
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  write_text(dir / "n.txt", "2.5\n");
  auto second = ev.evaluate(g.resolve(dir / "out"));
  EXPECT_EQ(second.computed_count(), 1u);
  EXPECT_EQ(number(second, "r"), 2.5);
  // A different size, through a fresh evaluator reading the disk level.
  write_text(dir / "n.txt", "-12.75\n");
  auto third = Evaluator(disk_in(dir / "cache")).evaluate(g.resolve(dir / "out"));
  EXPECT_EQ(number(third, "r"), -12.75);
}

// n (42) -> w writes out/n.txt.
json writer_graph(double value = 42) {
  return graph_doc(
      {{"n", {{"type", "const.number"}, {"params", {{"value", value}}}}},
       {"w", {{"type", "util.write_number"}, {"inputs", {{"in", "n"}}}, {"params", {{"path", "n.txt"}}}}}});
}

TEST(Cache, FileWritingNodeRerunsWhenItsFileIsDeletedOrChanged) {
  TempDir dir;
  auto rg = load(writer_graph(), dir.path()).resolve(dir / "out");
  const fs::path file = dir / "out" / "n.txt";
  Evaluator ev(disk_in(dir / "cache"));
  EXPECT_EQ(computed_ids(ev.evaluate(rg)), (Ids{"n", "w"}));
  EXPECT_EQ(read_text(file), "42\n");
  EXPECT_EQ(ev.evaluate(rg).computed_count(), 0u);

  // n stays in memory; only the writer runs again.
  fs::remove(file);
  EXPECT_EQ(computed_ids(ev.evaluate(rg)), (Ids{"w"}));
  EXPECT_EQ(read_text(file), "42\n");

  write_text(file, "something else\n");
  EXPECT_EQ(computed_ids(ev.evaluate(rg)), (Ids{"w"}));
  EXPECT_EQ(read_text(file), "42\n");

  // Same size. The pause outlasts a coarse file clock tick (see InputFileContentIsPartOfTheKey).
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  write_text(file, "43\n");
  EXPECT_EQ(computed_ids(ev.evaluate(rg)), (Ids{"w"}));
  EXPECT_EQ(read_text(file), "42\n");

  // The disk level checks the file too.
  fs::remove(file);
  EXPECT_EQ(computed_ids(Evaluator(disk_in(dir / "cache")).evaluate(rg)), (Ids{"n", "w"}));
  EXPECT_EQ(read_text(file), "42\n");
  EXPECT_EQ(Evaluator(disk_in(dir / "cache")).evaluate(rg).computed_count(), 0u);
}

uint64_t folder_bytes(const fs::path& dir) {
  uint64_t total = 0;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return 0;
  for (auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) total += e.file_size();
  return total;
}

TEST(Cache, DiskBudgetKeepsTheFolderSmall) {
  TempDir dir;
  CacheOptions o = disk_in(dir / "cache");
  o.disk_budget_bytes = 100 * 1024;  // about six 16 KiB images
  for (int i = 0; i < 20; ++i) {
    Evaluator ev(o);
    auto rg =
        load(graph_doc(
                 {{"img",
                   {{"type", "util.image"}, {"params", {{"width", 64}, {"height", 64}, {"value", i}}}}}}),
             dir.path())
            .resolve(dir / "out");
    ev.evaluate(rg);
    EXPECT_LE(folder_bytes(dir / "cache"), o.disk_budget_bytes) << "after " << i + 1 << " images";
  }
  EXPECT_GE(cache_entries(dir / "cache").size(), 3u);  // eviction stops near the budget, not at zero
}

TEST(Cache, DiskEvictionRemovesLeastRecentlyUsedFirst) {
  TempDir dir;
  CacheOptions o = disk_in(dir / "cache");
  Cache cache(o);
  texgraph::Image img(texgraph::ImageBuffer(32, 32, 1, 0.5f), texgraph::ImageRole::Data);
  std::vector<texgraph::Hash128> keys;
  auto now = std::chrono::system_clock::now().time_since_epoch();
  int64_t now_s = std::chrono::duration_cast<std::chrono::seconds>(now).count();
  for (uint64_t i = 0; i < 10; ++i) {
    keys.push_back({i + 1, 77});
    ASSERT_TRUE(cache.disk_store(keys.back(), img));
    // Entry i was last used 1000 - 10 i seconds ago.
    timespec times[2] = {{now_s - 1000 + int64_t(i) * 10, 0}, {now_s - 1000 + int64_t(i) * 10, 0}};
    ASSERT_EQ(::utimensat(AT_FDCWD, cache.entry_path(keys.back()).c_str(), times, 0), 0);
  }
  ASSERT_TRUE(cache.disk_load(keys[0]));  // a load counts as a use: entry 0 is now the most recent
  uint64_t entry_size = fs::file_size(cache.entry_path(keys[0]));
  CacheOptions small = o;
  small.disk_budget_bytes = 5 * entry_size;
  Cache(small).disk_evict();
  // Eviction goes down to 90% of the budget (4.5 entries): the six oldest (1..6) go.
  std::vector<bool> present;
  for (auto& k : keys) present.push_back(fs::exists(cache.entry_path(k)));
  EXPECT_EQ(present, (std::vector<bool>{true, false, false, false, false, false, false, true, true, true}));
}

TEST(Cache, MemoryBudgetBoundsTheInProcessLevel) {
  CacheOptions o;
  o.use_disk = false;
  o.memory_budget_bytes = 100 * 1024;
  Cache cache(o);
  std::vector<texgraph::Hash128> keys;
  for (uint64_t i = 0; i < 20; ++i) {
    keys.push_back({i + 1, 5});
    cache.memory_put(keys.back(), std::make_shared<texgraph::Image>(
                                      texgraph::ImageBuffer(64, 64, 1, float(i)), texgraph::ImageRole::Data));
    EXPECT_LE(cache.memory_bytes(), o.memory_budget_bytes);
  }
  EXPECT_TRUE(cache.memory_get(keys.back()));
  EXPECT_FALSE(cache.memory_get(keys.front()));
  // A get makes an entry recent: it survives the next puts while older ones go.
  ASSERT_TRUE(cache.memory_get(keys[15]));
  for (uint64_t i = 20; i < 24; ++i)
    cache.memory_put({i + 1, 5}, std::make_shared<texgraph::Image>(texgraph::ImageBuffer(64, 64, 1),
                                                                   texgraph::ImageRole::Data));
  EXPECT_TRUE(cache.memory_get(keys[15]));
  EXPECT_FALSE(cache.memory_get(keys[16]));
}

TEST(Cache, EvaluatorsOnOneFolderAtOnce) {
  TempDir dir;
  auto rg = load(sleep_chain(20), dir.path()).resolve(dir / "out");
  std::vector<double> results(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back(
        [&, i] { results[size_t(i)] = number(Evaluator(disk_in(dir / "cache")).evaluate(rg), "s3"); });
  for (auto& t : threads) t.join();
  for (double v : results) EXPECT_EQ(v, 6.0);
  EXPECT_EQ(cache_entries(dir / "cache").size(), 3u);
  EXPECT_TRUE(broken_cache_entries(dir / "cache").empty());
}

// A watch session holds the disk stores back until it waits for a change.
TEST(Cache, DeferredDiskStoresAreWrittenOneAtATimeWhenAsked) {
  TempDir dir;
  auto rg = load(sleep_chain(), dir.path()).resolve(dir / "out");
  {
    Evaluator ev(disk_in(dir / "cache"));
    ev.cache().set_defer_disk_stores(true);
    EXPECT_EQ(ev.evaluate(rg).computed_count(), 3u);
    EXPECT_EQ(ev.cache().deferred_count(), 3u);
    EXPECT_TRUE(cache_entries(dir / "cache").empty());
    EXPECT_TRUE(ev.cache().write_one_deferred());
    EXPECT_EQ(cache_entries(dir / "cache").size(), 1u);
    while (ev.cache().write_one_deferred()) {
    }
    EXPECT_EQ(cache_entries(dir / "cache").size(), 3u);
  }
  Evaluator ev(disk_in(dir / "cache"));
  auto r = ev.evaluate(rg);
  EXPECT_EQ(r.computed_count(), 0u);
  EXPECT_EQ(number(r, "s3"), 6.0);
}

TEST(Cache, DroppedDeferredStoresNeverReachTheDisk) {
  TempDir dir;
  Cache cache(disk_in(dir / "cache"));
  auto image =
      std::make_shared<texgraph::Image>(texgraph::ImageBuffer(8, 8, 1, 3.f), texgraph::ImageRole::Data);
  cache.set_defer_disk_stores(true);
  cache.disk_store_later({1, 2}, image);
  cache.disk_store_later({3, 4}, image);
  EXPECT_FALSE(cache.disk_contains({1, 2}));
  EXPECT_TRUE(cache.write_one_deferred());  // the oldest first
  EXPECT_TRUE(cache.disk_contains({1, 2}));
  cache.drop_deferred();
  EXPECT_FALSE(cache.write_one_deferred());
  EXPECT_FALSE(cache.disk_contains({3, 4}));
  cache.set_defer_disk_stores(false);
  cache.disk_store_later({5, 6}, image);  // not deferring: written at once
  EXPECT_TRUE(cache.disk_contains({5, 6}));
  auto back = std::dynamic_pointer_cast<const texgraph::Image>(cache.disk_load({5, 6}));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->first().pixels, image->first().pixels);
}

TEST(Cache, DropUnusedSinceKeepsWhatWasGotOrPutAfterTheMark) {
  CacheOptions o;
  o.use_disk = false;
  Cache cache(o);
  auto value = [] {
    return std::make_shared<texgraph::Image>(texgraph::ImageBuffer(16, 16, 1), texgraph::ImageRole::Data);
  };
  for (uint64_t k = 1; k <= 3; ++k) cache.memory_put({k, 9}, value());
  const uint64_t one = cache.memory_bytes() / 3;
  const uint64_t mark = cache.memory_use_mark();
  EXPECT_TRUE(cache.memory_get({1, 9}));
  cache.memory_put({4, 9}, value());
  cache.memory_drop_unused_since(mark);
  EXPECT_TRUE(cache.memory_get({1, 9}));
  EXPECT_FALSE(cache.memory_get({2, 9}));
  EXPECT_FALSE(cache.memory_get({3, 9}));
  EXPECT_TRUE(cache.memory_get({4, 9}));
  EXPECT_EQ(cache.memory_bytes(), 2 * one);
}

}  // namespace
