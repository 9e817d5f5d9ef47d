// Warnings: what a node says about a probably-wrong result reaches EvalResult::warnings once, in
// topological order, and is replayed when the result is served from the memory or disk cache.
#include <gtest/gtest.h>

#include <algorithm>

#include "support.h"
#include "texgraph/json.h"

namespace {

using namespace tgtest;
using texgraph::CacheOptions;
using texgraph::Evaluator;
using texgraph::ParamType;

// test.warn: passes its input (or 0) plus `add` on, and warns `message` when it is not empty.
const bool registered = [] {
  texgraph::register_node_type(
      {.type = "test.warn",
       .doc = "Adds `add` to its input and warns `message` (a test node).",
       .inputs = {{.name = "in", .type = "number", .doc = "a number", .required = false}},
       .outputs = {{.name = "out", .type = "number", .doc = "in + add"}},
       .params =
           {{.name = "message",
             .type = ParamType::String,
             .default_value = "",
             .doc = "warning to give; empty gives none"},
            {.name = "add", .type = ParamType::Float, .default_value = 0.0, .doc = "added to the input"}}},
      [](texgraph::ComputeContext& ctx) {
        const auto in = ctx.input_as<texgraph::Number>("in");
        const std::string message = ctx.params().get_string("message");
        if (!message.empty()) ctx.warn(message);
        ctx.set_output(
            "out", std::make_shared<texgraph::Number>((in ? in->value : 0) + ctx.params().get_float("add")));
      },
      {.salt = "test.warn 1", .persist = true});  // persisted: the replay from the disk cache is tested
  return true;
}();

// a (warns "A") -> b (no warning) -> c (warns "C"); d on its own, warns "A" as well.
json chain(double add_c = 1) {
  return graph_doc(
      {{"a", {{"type", "test.warn"}, {"params", {{"message", "A"}, {"add", 1}}}}},
       {"b", {{"type", "test.warn"}, {"inputs", {{"in", "a"}}}, {"params", {{"add", 1}}}}},
       {"c",
        {{"type", "test.warn"}, {"inputs", {{"in", "b"}}}, {"params", {{"message", "C"}, {"add", add_c}}}}},
       {"d", {{"type", "test.warn"}, {"params", {{"message", "A"}}}}}},
      {"c", "d"});
}

using Said = std::vector<std::string>;
Said said(const texgraph::EvalResult& r) {
  Said out;
  for (auto& w : r.warnings) out.push_back(w.node + ":" + w.type + ":" + w.message);
  return out;
}

CacheOptions disk_in(const fs::path& dir) {
  CacheOptions o;
  o.use_disk = true;
  o.disk_dir = dir;
  return o;
}

TEST(Warnings, ReachTheResultOnceEachInTopologicalOrder) {
  ASSERT_TRUE(registered);
  TempDir dir;
  auto rg = load(chain(), dir.path()).resolve(dir / "out");
  Evaluator ev(disk_in(dir / "cache"));
  auto r = ev.evaluate(rg);
  EXPECT_EQ(number(r, "c"), 3.0);
  // "A" from two different nodes is two warnings; the order follows the graph's topological order.
  Said want{"a:test.warn:A", "c:test.warn:C", "d:test.warn:A"};
  Said got = said(r);
  std::sort(want.begin(), want.end());
  Said sorted = got;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, want);
  const auto pos = [&](const std::string& s) { return std::find(got.begin(), got.end(), s) - got.begin(); };
  EXPECT_LT(pos("a:test.warn:A"), pos("c:test.warn:C"));  // a is upstream of c
}

TEST(Warnings, ReplayedFromTheMemoryCache) {
  TempDir dir;
  auto rg = load(chain(), dir.path()).resolve(dir / "out");
  Evaluator ev(disk_in(dir / "cache"));
  const Said first = said(ev.evaluate(rg));
  auto again = ev.evaluate(rg);
  EXPECT_EQ(again.computed_count(), 0u);
  EXPECT_EQ(said(again), first);
}

TEST(Warnings, ReplayedFromTheDiskCacheIncludingSkippedUpstreamNodes) {
  TempDir dir;
  auto rg = load(chain(), dir.path()).resolve(dir / "out");
  Said first;
  {
    Evaluator ev(disk_in(dir / "cache"));
    first = said(ev.evaluate(rg));
  }
  Evaluator fresh(disk_in(dir / "cache"));
  auto r = fresh.evaluate(rg);
  EXPECT_EQ(r.computed_count(), 0u);
  // a is not even loaded (c is a hit), but its warning comes back with c's.
  EXPECT_EQ(stats_of(r, "a")->source, "skipped");
  EXPECT_EQ(said(r), first);
}

TEST(Warnings, AChangeDownstreamKeepsTheUpstreamWarnings) {
  TempDir dir;
  Evaluator ev(disk_in(dir / "cache"));
  ev.evaluate(load(chain(1), dir.path()).resolve(dir / "out"));
  auto r = ev.evaluate(load(chain(5), dir.path()).resolve(dir / "out"));
  EXPECT_EQ(computed_ids(r), (std::vector<std::string>{"c"}));
  EXPECT_EQ(number(r, "c"), 7.0);
  Said got = said(r);
  EXPECT_NE(std::find(got.begin(), got.end(), "a:test.warn:A"), got.end());
  EXPECT_NE(std::find(got.begin(), got.end(), "c:test.warn:C"), got.end());
}

TEST(Warnings, NoneWhenNoNodeWarns) {
  TempDir dir;
  auto doc = graph_doc({{"x", {{"type", "test.warn"}, {"params", {{"add", 2}}}}}});
  Evaluator ev(disk_in(dir / "cache"));
  auto r = ev.evaluate(load(doc, dir.path()).resolve(dir / "out"));
  EXPECT_EQ(number(r, "x"), 2.0);
  EXPECT_TRUE(r.warnings.empty());
}

}  // namespace
