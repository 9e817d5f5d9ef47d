// graphrun's shard plan: the K/N argument, which nodes accumulate, the identity of a shard's inputs and the
// checks a merge makes on a folder of shards.
#include "shard_plan.h"

#include <gtest/gtest.h>

#include <fstream>

#include "texgraph/json.h"

namespace graphrun {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("texgraph_shard_plan_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

TEST(ShardSpec, ParsesKOfNAndRefusesTheRest) {
  std::string why;
  auto s = parse_shard_spec("3/7", why);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->k, 3u);
  EXPECT_EQ(s->n, 7u);
  EXPECT_TRUE(parse_shard_spec("0/1", why));
  for (const char* bad : {"7/7", "8/7", "-1/4", "1/0", "a/4", "1/", "/4", "2", "1/4x", " 1/4", "1.0/4", ""}) {
    why.clear();
    EXPECT_FALSE(parse_shard_spec(bad, why)) << bad;
    EXPECT_NE(why.find("--shard"), std::string::npos) << bad;
  }
}

TEST(ShardSpec, ManifestNames) {
  EXPECT_EQ(shard_stem({2, 5}), "shard-2-of-5");
  auto s = shard_of_manifest_name("shard-2-of-5.json");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->k, 2u);
  EXPECT_EQ(s->n, 5u);
  EXPECT_FALSE(shard_of_manifest_name("shard-5-of-5.json"));
  EXPECT_FALSE(shard_of_manifest_name("shard-2-of-5.hist.sums"));
  EXPECT_FALSE(shard_of_manifest_name("xshard-2-of-5.json"));
}

// A graph with an image read from a file upstream of a "histogram"-like root: the identity follows the file's
// bytes and the upstream params, not the nodes downstream.
const char* kGraph = R"({
  "texgraph": 1,
  "parameters": { "gain": { "default": 1, "bind": ["scaled.offset"] }, "late": { "default": 2, "bind": ["after.offset"] } },
  "nodes": {
    "a":      { "type": "const.number", "params": { "value": 1 } },
    "b":      { "type": "const.number", "params": { "value": 2 } },
    "scaled": { "type": "math.add", "inputs": { "values": ["a", "b"] } },
    "after":  { "type": "math.add", "inputs": { "values": ["scaled", "b"] } }
  },
  "outputs": ["after"]
})";

TEST(ShardIdentity, FollowsUpstreamParamsAndTheGraphFileNotDownstream) {
  const fs::path dir = temp_dir("identity");
  const fs::path file = dir / "g.json";
  write(file, kGraph);
  auto identity = [&](const std::vector<std::string>& sets) {
    texgraph::Graph g = texgraph::Graph::load_file(file);
    for (auto& s : sets) g.set_assignment(s);
    return shard_identity(g.resolve(dir / "out"), {"scaled"}, file).hex();
  };
  const std::string base = identity({});
  EXPECT_EQ(identity({}), base) << "deterministic";
  EXPECT_NE(identity({"gain=3"}), base) << "a parameter bound upstream";
  EXPECT_NE(identity({"a.value=5"}), base) << "an upstream param";
  EXPECT_EQ(identity({"late=7"}), base) << "a parameter bound downstream only";
  write(file, std::string(kGraph) + "\n");
  EXPECT_NE(identity({}), base) << "the graph file's bytes";
}

TEST(ShardIdentity, FollowsTheContentOfFilesReadUpstream) {
  const fs::path dir = temp_dir("files");
  const fs::path img = dir / "in.pgm";
  write(img, "P2\n1 1\n255\n7\n");
  const fs::path file = dir / "g.json";
  write(file, R"({"texgraph": 1, "nodes": {"r": {"type": "image.read", "params": {"path": "in.pgm"}}}})");
  auto identity = [&] {
    return shard_identity(texgraph::Graph::load_file(file).resolve(dir / "out"), {"r"}, file).hex();
  };
  const std::string base = identity();
  write(img, "P2\n1 1\n255\n8\n");
  EXPECT_NE(identity(), base) << "same path, other bytes";
}

TEST(Accumulations, RefusesWholeContactConsumersAndGraphsWithoutHistograms) {
  const fs::path src = fs::path(TEXGRAPH_SOURCE_DIR) / "graphs";
  auto nodes_of = [&](const char* name) {
    texgraph::Graph g = texgraph::Graph::load_file(src / name);
    return accumulation_nodes(g.resolve(temp_dir("acc") / "out"));
  };
  // The default graph sums two histograms of its contacts: counts and depth-weighted (the grooves' depth).
  EXPECT_EQ(nodes_of("scratch_default.json"), (std::vector<std::string>{"hist", "hist_depth"}));
  EXPECT_EQ(nodes_of("scratch_texels.json"), std::vector<std::string>{"hist"});
  try {
    nodes_of("wear_mesh.json");
    FAIL() << "wear_mesh.json takes its contacts whole";
  } catch (const texgraph::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be merged from shards"), std::string::npos) << e.what();
  }
  const fs::path dir = temp_dir("nohist");
  write(dir / "g.json", kGraph);
  EXPECT_THROW(accumulation_nodes(texgraph::Graph::load_file(dir / "g.json").resolve(dir / "out")),
               texgraph::GraphError);
}

ShardManifest manifest(size_t k, size_t n, const std::string& part_bytes) {
  ShardManifest m;
  m.shard = {k, n};
  m.identity = "abc";
  m.graph = "g.json";
  m.version = "0";
  m.parts.push_back({"hist", shard_stem(m.shard) + ".hist.sums", part_bytes.size(),
                     texgraph::hash_bytes(part_bytes.data(), part_bytes.size()).hex()});
  return m;
}

void write_shard(const fs::path& dir, const ShardManifest& m, const std::string& part_bytes) {
  write(dir / m.parts[0].file, part_bytes);
  write(dir / (shard_stem(m.shard) + ".json"), manifest_to_json(m).dump());
}

std::string refusal(const fs::path& dir, const std::string& identity = "abc") {
  try {
    read_shard_folder(dir, identity, {"hist"});
  } catch (const texgraph::GraphError& e) {
    return e.what();
  }
  return "";
}

TEST(ShardFolder, AcceptsACompleteSetAndNamesTheShardAtFault) {
  const fs::path dir = temp_dir("folder");
  for (size_t k = 0; k < 3; ++k)
    write_shard(dir, manifest(k, 3, "sums" + std::to_string(k)), "sums" + std::to_string(k));
  EXPECT_EQ(read_shard_folder(dir, "abc", {"hist"}).size(), 3u);
  EXPECT_NE(refusal(dir, "xyz").find("shard-0-of-3.json"), std::string::npos) << "another identity";
  EXPECT_NE(refusal(dir, "xyz").find("other inputs"), std::string::npos);

  write(dir / "shard-1-of-3.hist.sums", "sums");  // truncated
  EXPECT_NE(refusal(dir).find("shard-1-of-3.hist.sums"), std::string::npos);
  EXPECT_NE(refusal(dir).find("truncated"), std::string::npos);
  write(dir / "shard-1-of-3.hist.sums", "sumsX");  // same length, other bytes
  EXPECT_NE(refusal(dir).find("corrupt"), std::string::npos);
  write(dir / "shard-1-of-3.hist.sums", "sums1");
  EXPECT_EQ(refusal(dir), "");

  write(dir / "shard-2-of-3.json", "{\"texgraph_shard\": 1, \"shard\": 2");  // cut short
  EXPECT_NE(refusal(dir).find("shard-2-of-3.json: corrupt shard manifest"), std::string::npos)
      << refusal(dir);
  fs::remove(dir / "shard-2-of-3.json");
  EXPECT_NE(refusal(dir).find("shard-2-of-3.json: shard 2 of 3 is missing"), std::string::npos)
      << refusal(dir);

  write_shard(dir, manifest(2, 3, "sums2"), "sums2");
  write_shard(dir, manifest(0, 2, "x"), "x");  // another split in the same folder
  EXPECT_NE(refusal(dir).find("different splits"), std::string::npos);
}

TEST(ShardFolder, ManifestRoundTripAndRefusals) {
  ShardManifest m = manifest(1, 4, "abc");
  m.sets = {"threshold=2", "resolution=[64,64]"};
  ShardManifest back = manifest_from_json(manifest_to_json(m));
  EXPECT_EQ(back.shard.k, 1u);
  EXPECT_EQ(back.shard.n, 4u);
  EXPECT_EQ(back.sets, m.sets);
  EXPECT_EQ(back.parts[0].hash, m.parts[0].hash);
  texgraph::json j = manifest_to_json(m);
  j["parts"][0]["file"] = "../elsewhere.sums";
  EXPECT_THROW(manifest_from_json(j), std::runtime_error);
  j = manifest_to_json(m);
  j["shard"] = 4;
  EXPECT_THROW(manifest_from_json(j), std::runtime_error);
  j = manifest_to_json(m);
  j.erase("identity");
  EXPECT_THROW(manifest_from_json(j), std::runtime_error);
}

}  // namespace
}  // namespace graphrun
