// graphrun as users run it (docs/graphrun.md): the informational commands, exit codes, stats,
// and what an invalid graph, a failing node or an interrupt leaves behind.
#include <gtest/gtest.h>
#include <signal.h>

#include <sstream>
#include <thread>

#include "support.h"
#include "texgraph/json.h"

namespace {

using namespace tgtest;
using Ids = std::vector<std::string>;

// s1 -> s2 -> s3 (util.sleep, disk-cached) -> w writes out/result.txt; result = 1 + 2 + 3.
json chain_graph(int ms = 0) {
  return graph_doc(
      {{"s1", {{"type", "util.sleep"}, {"params", {{"ms", ms}, {"add", 1}}}}},
       {"s2", {{"type", "util.sleep"}, {"inputs", {{"in", "s1"}}}, {"params", {{"ms", ms}, {"add", 2}}}}},
       {"s3", {{"type", "util.sleep"}, {"inputs", {{"in", "s2"}}}, {"params", {{"ms", ms}, {"add", 3}}}}},
       {"w",
        {{"type", "util.write_number"}, {"inputs", {{"in", "s3"}}}, {"params", {{"path", "result.txt"}}}}}});
}

fs::path write_graph(const TempDir& dir, const json& doc, const std::string& name = "g.json") {
  write_text(dir / name, doc.dump(2));
  return dir / name;
}

// Arguments for a run of `graph` with its own --out and --cache under `dir`.
std::vector<std::string> run_args(const TempDir& dir, const fs::path& graph,
                                  std::vector<std::string> extra = {}) {
  std::vector<std::string> a{graph.string(),           "--out", (dir / "out").string(), "--cache",
                             (dir / "cache").string(), "-q"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> listed_types(const TempDir& dir) {
  auto r = graphrun({"--list-nodes"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> types;
  for (auto& l : lines_of(r.out)) types.push_back(l.substr(0, l.find(' ')));
  return types;
}

TEST(Graphrun, ListNodesListsEveryRegisteredType) {
  TempDir dir;
  auto types = listed_types(dir);
  for (auto* t : texgraph::all_node_types()) {
    if (t->spec.type.rfind("test.", 0) == 0) continue;  // registered by this test binary only
    EXPECT_NE(std::find(types.begin(), types.end(), t->spec.type), types.end()) << t->spec.type;
  }
  EXPECT_TRUE(std::is_sorted(types.begin(), types.end()));
}

TEST(Graphrun, DescribeDocumentsOneType) {
  TempDir dir;
  auto r = graphrun({"--describe", "util.sleep"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("util.sleep (version 1)", 0), 0u) << r.out;
  for (const char* word : {"inputs:", "outputs:", "params:", "ms", "add", "range [0, 3600000]"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word << " in\n" << r.out;
}

TEST(Graphrun, DescribeUnknownTypeSuggestsName) {
  TempDir dir;
  auto r = graphrun({"--describe", "util.slep"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("(did you mean 'util.sleep'?)"), std::string::npos) << r.err;
}

TEST(Graphrun, SchemaIsJsonListingEveryType) {
  TempDir dir;
  auto r = graphrun({"--schema"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json schema;
  ASSERT_NO_THROW(schema = json::parse(r.out));
  EXPECT_TRUE(schema.contains("$schema"));
  auto enum_types =
      schema.at("properties").at("nodes").at("additionalProperties").at("properties").at("type").at("enum");
  std::vector<std::string> in_schema = enum_types.get<std::vector<std::string>>();
  EXPECT_EQ(in_schema, listed_types(dir));
  // One if/then per type, carrying its params (util.sleep's ms with its bounds).
  bool found = false;
  for (auto& v : schema["properties"]["nodes"]["additionalProperties"]["allOf"]) {
    if (v["if"]["properties"]["type"]["const"] != "util.sleep") continue;
    found = true;
    auto ms = v["then"]["properties"]["params"]["properties"]["ms"];
    EXPECT_EQ(ms["type"], "integer");
    EXPECT_EQ(ms["minimum"], 0);
  }
  EXPECT_TRUE(found);
}

TEST(Graphrun, DotPrintsNodesAndEdges) {
  TempDir dir;
  auto r = graphrun(run_args(dir, write_graph(dir, chain_graph()), {"--dot"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("digraph", 0), 0u);
  for (const char* edge : {"\"s1\" -> \"s2\"", "\"s2\" -> \"s3\"", "\"s3\" -> \"w\""})
    EXPECT_NE(r.out.find(edge), std::string::npos) << edge << " in\n" << r.out;
  EXPECT_NE(r.out.find("util.write_number"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Graphrun, VersionAndHelp) {
  TempDir dir;
  auto v = graphrun({"--version"}, dir.path());
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find(texgraph::version()), std::string::npos);
  EXPECT_EQ(graphrun({"--help"}, dir.path()).exit_code, 0);
  EXPECT_EQ(graphrun({"--no-such-flag"}, dir.path()).exit_code, 2);
}

TEST(Graphrun, DryRunComputesAndWritesNothing) {
  TempDir dir;
  auto graph = write_graph(dir, chain_graph(3000));
  auto r = graphrun(run_args(dir, graph, {"--dry-run"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(r.seconds, 2.5) << "three 3 s sleeps would have run";
  EXPECT_NE(r.out.find("nothing computed"), std::string::npos) << r.out;
  for (const char* id : {"s1", "s2", "s3", "w"}) EXPECT_NE(r.out.find(id), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("would compute"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_TRUE(cache_entries(dir / "cache").empty());
}

TEST(Graphrun, DryRunShowsCacheHits) {
  TempDir dir;
  auto graph = write_graph(dir, chain_graph());
  ASSERT_EQ(graphrun(run_args(dir, graph), dir.path()).exit_code, 0);
  auto r = graphrun(run_args(dir, graph, {"--dry-run", "--set", "s3.add=4"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::map<std::string, std::string> plan;
  for (auto& l : lines_of(r.out)) {
    std::istringstream in(l);
    std::string id, type, source;
    in >> id >> type;
    std::getline(in, source);
    if (type.find('.') != std::string::npos) plan[id] = source.substr(source.find_first_not_of(' '));
  }
  EXPECT_EQ(plan["s3"], "would compute");
  EXPECT_EQ(plan["w"], "would compute");
  EXPECT_EQ(plan["s2"], "disk");
  EXPECT_EQ(plan["s1"], "skipped");
  EXPECT_EQ(read_text(dir / "out" / "result.txt"), "6\n");  // the earlier output is untouched
}

TEST(Graphrun, StatsJsonHasTheDocumentedFields) {
  TempDir dir;
  auto graph = write_graph(dir, chain_graph());
  auto r = graphrun(run_args(dir, graph, {"--stats-json", (dir / "stats.json").string()}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json j = json::parse(read_text(dir / "stats.json"));
  ASSERT_TRUE(j.at("total_seconds").is_number());
  EXPECT_GE(j["total_seconds"].get<double>(), 0.0);
  ASSERT_TRUE(j.at("nodes").is_array());
  Ids ids;
  for (auto& n : j["nodes"]) {
    ASSERT_TRUE(n.at("id").is_string());
    ASSERT_TRUE(n.at("type").is_string());
    ASSERT_TRUE(n.at("seconds").is_number());
    ASSERT_TRUE(n.at("cache") == "hit" || n.at("cache") == "computed") << n.dump();
    ids.push_back(n["id"]);
    EXPECT_EQ(n["cache"], "computed");
  }
  EXPECT_EQ(ids, (Ids{"s1", "s2", "s3", "w"}));  // dependencies first
  EXPECT_EQ(j["nodes"][3]["type"], "util.write_number");
  EXPECT_EQ(read_text(dir / "out" / "result.txt"), "6\n");
}

TEST(Graphrun, SecondRunIsAllHits) {
  TempDir dir;
  auto graph = write_graph(dir, chain_graph());
  ASSERT_EQ(graphrun(run_args(dir, graph), dir.path()).exit_code, 0);
  auto r = graphrun(run_args(dir, graph, {"--stats-json", (dir / "stats.json").string()}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (auto& [id, c] : stats_cache_column(dir / "stats.json")) EXPECT_EQ(c, "hit") << id;
}

TEST(Graphrun, DownstreamParamChangeComputesOnlyItAndItsConsumers) {
  TempDir dir;
  auto graph = write_graph(dir, chain_graph());
  auto stats = (dir / "stats.json").string();
  ASSERT_EQ(graphrun(run_args(dir, graph), dir.path()).exit_code, 0);
  auto r = graphrun(run_args(dir, graph, {"--set", "s3.add=10", "--stats-json", stats}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(computed_in(stats), (Ids{"s3", "w"}));
  EXPECT_EQ(read_text(dir / "out" / "result.txt"), "13\n");
  // Upstream change: s2 and everything after it.
  r = graphrun(run_args(dir, graph, {"--set", "s2.add=20", "--set", "s3.add=10", "--stats-json", stats}),
               dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(computed_in(stats), (Ids{"s2", "s3", "w"}));
  EXPECT_EQ(read_text(dir / "out" / "result.txt"), "31\n");
}

TEST(Graphrun, GraphParameterSetThroughBind) {
  TempDir dir;
  json doc = chain_graph();
  doc["parameters"] = {{"last", {{"default", 3}, {"bind", {"s3.add"}}, {"min", 0}}}};
  auto graph = write_graph(dir, doc);
  auto r = graphrun(run_args(dir, graph, {"--set", "last=0.5"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir / "out" / "result.txt"), "3.5\n");
}

TEST(Graphrun, EditedInputFileIsRecomputed) {
  TempDir dir;
  write_text(dir / "n.txt", "5\n");
  auto graph = write_graph(
      dir,
      graph_doc(
          {{"r", {{"type", "util.read_number"}, {"params", {{"path", "n.txt"}}}}},
           {"w",
            {{"type", "util.write_number"}, {"inputs", {{"in", "r"}}}, {"params", {{"path", "r.txt"}}}}}}));
  auto stats = (dir / "stats.json").string();
  ASSERT_EQ(graphrun(run_args(dir, graph), dir.path()).exit_code, 0);
  EXPECT_EQ(read_text(dir / "out" / "r.txt"), "5\n");
  ASSERT_EQ(graphrun(run_args(dir, graph, {"--stats-json", stats}), dir.path()).exit_code, 0);
  EXPECT_TRUE(computed_in(stats).empty());
  write_text(dir / "n.txt", "7\n");
  ASSERT_EQ(graphrun(run_args(dir, graph, {"--stats-json", stats}), dir.path()).exit_code, 0);
  EXPECT_EQ(computed_in(stats), (Ids{"r", "w"}));
  EXPECT_EQ(read_text(dir / "out" / "r.txt"), "7\n");
}

TEST(Graphrun, WrittenFileIsRewrittenWhenDeletedOrChanged) {
  TempDir dir;
  auto graph = write_graph(dir, chain_graph());
  auto stats = (dir / "stats.json").string();
  auto out = dir / "out" / "result.txt";
  ASSERT_EQ(graphrun(run_args(dir, graph), dir.path()).exit_code, 0);
  fs::remove(out);
  ASSERT_EQ(graphrun(run_args(dir, graph, {"--stats-json", stats}), dir.path()).exit_code, 0);
  EXPECT_EQ(computed_in(stats), (Ids{"w"}));  // s3 comes from the cache
  EXPECT_EQ(read_text(out), "6\n");
  write_text(out, "9\n");
  ASSERT_EQ(graphrun(run_args(dir, graph, {"--stats-json", stats}), dir.path()).exit_code, 0);
  EXPECT_EQ(computed_in(stats), (Ids{"w"}));
  EXPECT_EQ(read_text(out), "6\n");
}

// --- exit codes -------------------------------------------------------------------------------

TEST(Graphrun, InvalidGraphExits2AndWritesNothing) {
  TempDir dir;
  json doc = chain_graph();
  doc["nodes"]["s2"]["params"]["ms"] = -1;
  doc["nodes"]["s3"]["params"]["ad"] = 3;
  doc["nodes"]["w"]["inputs"]["in"] = "s4";
  auto graph = write_graph(dir, doc);
  auto r = graphrun(run_args(dir, graph, {"--stats-json", (dir / "stats.json").string()}), dir.path());
  EXPECT_EQ(r.exit_code, 2);
  auto errs = lines_of(r.err);
  ASSERT_EQ(errs.size(), 3u) << r.err;
  for (auto& l : errs) {
    EXPECT_EQ(l.rfind("graphrun: error: " + graph.string() + ": node '", 0), 0u) << l;
  }
  EXPECT_NE(r.err.find("(/nodes/s2/params/ms)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(/nodes/s3/params/ad)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(/nodes/w/inputs/in)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "stats.json"));
  EXPECT_TRUE(cache_entries(dir / "cache").empty());
}

TEST(Graphrun, MalformedJsonExits2WithLineAndColumn) {
  TempDir dir;
  write_text(dir / "bad.json", "{\n  \"texgraph\": 1,\n  ]\n}\n");
  auto r = graphrun(run_args(dir, dir / "bad.json"), dir.path());
  EXPECT_EQ(r.exit_code, 2);
  // A key was expected where the stray ']' stands: line 3, column 3.
  EXPECT_NE(r.err.find("line 3, column 3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Graphrun, BadSetExits2AndWritesNothing) {
  TempDir dir;
  json doc = chain_graph();
  doc["parameters"] = {{"last", {{"default", 3}, {"bind", {"s3.add"}}}}};
  auto graph = write_graph(dir, doc);
  // Unknown name, unknown node param, bad value: all three reported at once.
  auto r = graphrun(run_args(dir, graph, {"--set", "lst=1", "--set", "s1.ms=fast", "--set", "s2.mss=1"}),
                    dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'lst' is not a parameter"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(did you mean 'last'?)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("node 's1' param 'ms'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(did you mean 'ms'?)"), std::string::npos) << r.err;
  EXPECT_EQ(lines_of(r.err).size(), 3u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Graphrun, FailingNodeExits3NamingIt) {
  TempDir dir;
  auto graph = write_graph(
      dir,
      graph_doc(
          {{"ok", {{"type", "util.sleep"}, {"params", {{"ms", 0}}}}},
           {"bad",
            {{"type", "util.fail"}, {"inputs", {{"in", "ok"}}}, {"params", {{"message", "no good"}}}}}}));
  auto r = graphrun(run_args(dir, graph), dir.path());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("node 'bad'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no good"), std::string::npos) << r.err;
}

TEST(Graphrun, FailingNodeLeavesEarlierOutputsIntact) {
  TempDir dir;
  auto graph = write_graph(dir, chain_graph());
  ASSERT_EQ(graphrun(run_args(dir, graph), dir.path()).exit_code, 0);
  json doc = chain_graph();
  doc["nodes"]["f"] = {{"type", "util.fail"}, {"inputs", {{"in", "s3"}}}};
  doc["nodes"]["w"]["inputs"]["in"] = "f";
  auto r = graphrun(run_args(dir, write_graph(dir, doc)), dir.path());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(read_text(dir / "out" / "result.txt"), "6\n");
  EXPECT_TRUE(broken_cache_entries(dir / "cache").empty());
}

TEST(Graphrun, SigintDuringALongNodeExits130WithinASecond) {
  TempDir dir;
  auto graph = write_graph(dir, graph_doc({{"long", {{"type", "util.sleep"}, {"params", {{"ms", 30000}}}}}}));
  // Without -q graphrun reports progress of nodes running longer than 0.5 s: then it is computing.
  Child child({graph.string(), "--out", (dir / "out").string(), "--no-cache"}, dir.path());
  ASSERT_TRUE(child.wait_for_stderr("long:", std::chrono::seconds(20))) << child.err_so_far();
  auto sent = std::chrono::steady_clock::now();
  child.send(SIGINT);
  auto r = child.wait();
  double after = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_LT(after, 1.0);
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
}

TEST(Graphrun, SameFilesForAnyThreadCount) {
  TempDir dir;
  // A lattice of sums: node (r, c) adds (r, c-1) and (r-1, c) to an offset with a long binary
  // expansion, so any change of order would show in the written digits. Every last-row node is written.
  json nodes = json::object();
  const int rows = 8, cols = 8;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      json srcs = json::array();
      if (c > 0) srcs.push_back(id("r", r) + id("c", c - 1));
      if (r > 0) srcs.push_back(id("r", r - 1) + id("c", c));
      json n = {{"type", "math.add"}, {"params", {{"offset", 1.0 / (3 + r * cols + c)}}}};
      if (!srcs.empty()) n["inputs"] = {{"values", srcs}};
      nodes[id("r", r) + id("c", c)] = n;
    }
  for (int c = 0; c < cols; ++c)
    nodes[id("w", c)] = {{"type", "util.write_number"},
                         {"inputs", {{"in", id("r", rows - 1) + id("c", c)}}},
                         {"params", {{"path", id("col", c) + ".txt"}}}};
  auto graph = write_graph(dir, graph_doc(nodes));
  std::map<std::string, std::string> files[2];
  for (int t : {1, 2}) {
    auto out = dir / id("out", t);
    auto r =
        graphrun({graph.string(), "--out", out.string(), "--no-cache", "-q", "--threads", std::to_string(t)},
                 dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (auto& e : fs::directory_iterator(out))
      files[t - 1][e.path().filename().string()] = read_text(e.path());
  }
  EXPECT_EQ(files[0].size(), size_t(cols));
  EXPECT_EQ(files[0], files[1]);
}

}  // namespace
