#pragma once
// The pure pieces of splitting a run into shards: the K/N argument, which nodes accumulate, the identity
// of a shard's inputs, the shard manifest and the checks a merge makes before it trusts a folder of shards.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "texgraph/hash.h"
#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace graphrun {

struct ShardSpec {
  size_t k = 0, n = 1;  // shard k (0-based) of n
};

// "K/N" with 0 <= K < N; nullopt and `error` set otherwise.
std::optional<ShardSpec> parse_shard_spec(const std::string& text, std::string& error);

// The histogram nodes the outputs depend on (the sums that merge exactly), in id order. Throws
// texgraph::GraphError when there are none, or when another node the outputs need takes contacts
// whole (its result cannot be put together from shards).
std::vector<std::string> accumulation_nodes(const texgraph::ResolvedGraph& graph);

// The nodes `roots` depend on, themselves included.
std::set<std::string> upstream_of(const texgraph::ResolvedGraph& graph,
                                  const std::vector<std::string>& roots);

// What a shard's sums depend on: the runtime's version, the graph file's bytes, and every node the
// accumulations depend on (type, version, resolved params and --set values, inputs, and the content of
// the files they read, such as the scene). Nodes downstream of the accumulations are not in it: they run
// once, at the merge.
texgraph::Hash128 shard_identity(const texgraph::ResolvedGraph& graph,
                                 const std::vector<std::string>& accumulations,
                                 const std::filesystem::path& graph_file);

// "shard-K-of-N": the stem of a shard's files in the shard folder.
std::string shard_stem(const ShardSpec& s);
// K and N of "shard-K-of-N.json", nullopt for any other name.
std::optional<ShardSpec> shard_of_manifest_name(const std::string& filename);

struct ShardPart {
  std::string node;  // the accumulation node
  std::string file;  // its partial sums, relative to the shard folder
  uint64_t bytes = 0;
  std::string hash;  // Hash128 hex of the file's bytes
};

struct ShardManifest {
  ShardSpec shard;
  std::string identity;  // shard_identity, hex
  std::string graph, version;
  std::vector<std::string> sets;
  std::vector<ShardPart> parts;  // in node id order
};

texgraph::json manifest_to_json(const ShardManifest& m);
// Throws std::runtime_error naming what is wrong (missing key, wrong type).
ShardManifest manifest_from_json(const texgraph::json& j);

// Reads and checks every shard of the folder against this graph's identity and accumulations: all N
// manifests present, one N, each parseable, the same identity, and each part file present with the bytes
// its manifest recorded. Returns the manifests in shard order; throws texgraph::GraphError naming the
// shard file at fault.
std::vector<ShardManifest> read_shard_folder(const std::filesystem::path& dir, const std::string& identity,
                                             const std::vector<std::string>& accumulations);

}  // namespace graphrun
