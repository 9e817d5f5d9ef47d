// Implementation identity in cache keys, through the disk cache that graphrun and other processes share.
// Its own executable: it replaces the built-in filter.box, which no other test in the process may see.
#include <gtest/gtest.h>

#include <algorithm>

#include "api_support.h"
#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;

constexpr const char* kSmooth = R"({
  "texgraph": 1,
  "nodes": {
    "grad":   { "type": "util.gradient", "params": { "resolution": [8, 8], "channels": 1 } },
    "smooth": { "type": "filter.box", "inputs": { "image": "grad" }, "params": { "radius": 1 } },
    "write":  { "type": "image.write", "inputs": { "image": "smooth" },
                "params": { "path": "smooth.png", "bits": "16" } }
  }
})";

CacheOptions disk_at(const fs::path& dir) {
  CacheOptions c;
  c.disk_dir = dir;
  return c;
}

std::string source_of(const EvalResult& r, const std::string& id) {
  for (auto& n : r.nodes)
    if (n.id == id) return n.source;
  return "(not in the result)";
}

// Sets every sample of the input image to `value`.
ComputeFn constant_fill(float value) {
  return [value](ComputeContext& ctx) {
    auto out = std::make_shared<Image>(*ctx.input_as<Image>("image"));
    for (auto& t : out->tiles) std::fill(t.buffer.pixels.begin(), t.buffer.pixels.end(), value);
    ctx.set_output("image", out);
  };
}

// The "source" graphrun's --stats-json gives a node.
std::string graphrun_source(const std::string& stats_json, const std::string& id) {
  json stats = json::parse(stats_json);
  for (auto& n : stats["nodes"])
    if (n.value("id", "") == id) return n.value("source", "");
  return "(not in the stats)";
}

TEST(ApiOverride, AHostsReplacementOfABuiltInNeverReachesGraphrunThroughTheDiskCache) {
  TempDir tmp;
  const fs::path cache = tmp.path() / "cache", graph = tmp.path() / "smooth.json";
  write_text(graph, kSmooth);

  // graphrun alone, on a cache folder of its own: the reference bytes.
  const std::string graphrun = TEXGRAPH_GRAPHRUN;
  RunResult ref = run("'" + graphrun + "' '" + graph.string() + "' --out '" + (tmp.path() / "ref").string() +
                      "' --cache '" + (tmp.path() / "ref_cache").string() + "'");
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  const std::string reference = read_text(tmp.path() / "ref" / "smooth.png");
  ASSERT_FALSE(reference.empty());

  // Without replace, registering the built-in's name again is refused and the built-in stays.
  const NodeType* builtin = find_node_type("filter.box");
  ASSERT_NE(builtin, nullptr);
  EXPECT_TRUE(builtin->builtin);
  EXPECT_THROW(register_node_type(builtin->spec, constant_fill(12345.f)), std::invalid_argument);
  EXPECT_EQ(find_node_type("filter.box"), builtin);

  // The host replaces it and even opts into the disk cache: the worst case.
  HostTypeOptions options;
  options.replace = true;
  options.persist = true;
  options.salt = "my-studio-box 1";
  register_node_type(builtin->spec, constant_fill(12345.f), options);
  ASSERT_NE(find_node_type("filter.box"), builtin);
  Graph g = Graph::load_file(graph);
  EvalResult host = Evaluator(disk_at(cache)).evaluate(g.resolve(tmp.path() / "host_out"));
  EXPECT_EQ(source_of(host, "smooth"), "computed");
  Graph smooth_only = g;
  smooth_only.set_outputs({"smooth"});  // with the written file in place, smooth is not needed at all
  EvalResult again = Evaluator(disk_at(cache)).evaluate(smooth_only.resolve(tmp.path() / "host_out"));
  EXPECT_EQ(source_of(again, "smooth"), "disk")
      << "the host's persisted values should be on disk for the host";
  EXPECT_EQ(std::dynamic_pointer_cast<const Image>(again.value("smooth"))->first().at(0, 0, 0), 12345.f);

  // graphrun on the same cache folder: its built-in filter.box has another identity, so it computes.
  RunResult r =
      run("'" + graphrun + "' '" + graph.string() + "' --out '" + (tmp.path() / "out").string() +
          "' --cache '" + cache.string() + "' --stats-json '" + (tmp.path() / "stats.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string stats = read_text(tmp.path() / "stats.json");
  EXPECT_EQ(graphrun_source(stats, "grad"), "disk") << "the built-in gradient is shared as before";
  EXPECT_EQ(graphrun_source(stats, "smooth"), "computed") << "graphrun was served the host's filter.box";
  EXPECT_TRUE(read_text(tmp.path() / "out" / "smooth.png") == reference)
      << "graphrun's smooth.png differs from the one it makes on a cache of its own";
}

TEST(ApiOverride, HostTypesAreCachedInMemoryOnlyUnlessTheyOptIn) {
  TempDir tmp;
  const fs::path cache = tmp.path() / "cache";
  NodeSpec spec = find_node_type("filter.box")->spec;
  spec.type = "plugin.flat";
  ASSERT_EQ(spec.cache, CachePolicy::Disk);
  register_node_type(spec, constant_fill(7.f), {.salt = "flat 1"});
  EXPECT_EQ(find_node_type("plugin.flat")->spec.cache, CachePolicy::Memory);
  Graph g = Graph::load_string(R"({"texgraph": 1, "nodes": {
      "grad": {"type": "util.gradient", "params": {"resolution": [4, 4], "channels": 1}},
      "flat": {"type": "plugin.flat", "inputs": {"image": "grad"}}}})",
                               tmp.path());
  const ResolvedGraph resolved = g.resolve(tmp.path() / "out");
  Evaluator first(disk_at(cache));
  first.evaluate(resolved);
  EXPECT_EQ(source_of(first.evaluate(resolved), "flat"), "memory");
  EvalResult fresh = Evaluator(disk_at(cache)).evaluate(resolved);  // nothing in memory
  EXPECT_EQ(source_of(fresh, "grad"), "disk");
  EXPECT_EQ(source_of(fresh, "flat"), "computed") << "a host type's value reached the disk cache";
}

TEST(ApiOverride, PersistNeedsASalt) {
  NodeSpec spec = find_node_type("filter.box")->spec;
  spec.type = "plugin.unsalted";
  EXPECT_THROW(register_node_type(spec, constant_fill(1.f), {.persist = true}), std::invalid_argument);
  EXPECT_EQ(find_node_type("plugin.unsalted"), nullptr);
}

TEST(ApiOverride, TwoPluginsOfOneTypeNameAndVersionWithOtherSaltsDoNotCollide) {
  TempDir tmp;
  const fs::path cache = tmp.path() / "cache";
  NodeSpec spec = find_node_type("filter.box")->spec;
  spec.type = "my.invert";
  spec.version = 1;
  Graph g = Graph::load_string(R"({"texgraph": 1, "nodes": {
      "grad": {"type": "util.gradient", "params": {"resolution": [4, 4], "channels": 1}},
      "inv": {"type": "my.invert", "inputs": {"image": "grad"}}}})",
                               tmp.path());
  auto value_of = [&](const EvalResult& r) {
    return std::dynamic_pointer_cast<const Image>(r.value("inv"))->first().at(0, 0, 0);
  };
  auto evaluate = [&] { return Evaluator(disk_at(cache)).evaluate(g.resolve(tmp.path() / "out")); };

  register_node_type(spec, constant_fill(1.f), {.salt = "plugin A 1.0", .persist = true});
  EvalResult a = evaluate();
  EXPECT_EQ(value_of(a), 1.f);
  register_node_type(spec, constant_fill(2.f), {.salt = "plugin B 1.0", .replace = true, .persist = true});
  EvalResult b = evaluate();
  EXPECT_EQ(source_of(b, "inv"), "computed");
  EXPECT_EQ(value_of(b), 2.f) << "plugin B was served plugin A's value";
  // Back to A: its own value comes from disk, so the salt (not chance) decides what is shared.
  register_node_type(spec, constant_fill(1.f), {.salt = "plugin A 1.0", .replace = true, .persist = true});
  EvalResult a2 = evaluate();
  EXPECT_EQ(source_of(a2, "inv"), "disk");
  EXPECT_EQ(value_of(a2), 1.f);
}

TEST(ApiOverride, UnknownPortTypesAreRefusedAtRegistrationNamingThePort) {
  NodeSpec spec = find_node_type("filter.box")->spec;
  spec.type = "plugin.typo";
  spec.inputs[0].type = "imagee";
  try {
    register_node_type(spec, constant_fill(1.f));
    FAIL() << "a port type typo was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("plugin.typo"), std::string::npos) << m;
    EXPECT_NE(m.find("port 'image'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'image'"), std::string::npos) << m;
  }
  EXPECT_EQ(find_node_type("plugin.typo"), nullptr);
  register_port_type("imagee");  // a host's own value type
  EXPECT_NO_THROW(register_node_type(spec, constant_fill(1.f)));
}

TEST(ApiOverride, BuiltInsCarryTheLibrarysBuildId) {
  const std::string id = build_id();
  EXPECT_EQ(id.rfind(std::string(version()) + "+", 0), 0u) << id;
  EXPECT_EQ(id.size(), std::string(version()).size() + 1 + 16) << id;
  for (const NodeType* t : all_node_types()) {
    if (t->builtin) {
      EXPECT_EQ(t->identity, "builtin:" + id) << t->spec.type;
    }
  }
}

}  // namespace
