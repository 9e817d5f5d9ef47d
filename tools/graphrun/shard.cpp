#include "shard.h"

#include <fmt/format.h>

#include <sstream>

#include "texgraph/atomic_file.h"

namespace graphrun {

namespace {

std::vector<std::string> request_sets(const GraphRequest& r) {
  std::vector<std::string> sets;
  if (!r.set_file.empty()) sets.push_back("--set-file " + r.set_file);
  sets.insert(sets.end(), r.sets.begin(), r.sets.end());
  return sets;
}

}  // namespace

texgraph::EvalResult run_shard(const GraphRequest& request, const ShardSpec& shard,
                               texgraph::Evaluator& evaluator, const texgraph::EvalOptions& options,
                               bool quiet) {
  if (!request.only.empty())
    throw texgraph::GraphError({{"--shard", "", "", "", "--only cannot be combined with --shard"}});
  const LoadedGraph whole = load_graph(request);
  const std::vector<std::string> accumulations = accumulation_nodes(whole.resolved);
  const std::string identity = shard_identity(whole.resolved, accumulations, whole.path).hex();

  // Only what the sums need: the nodes downstream of them (and their inputs) would not validate without
  // the histograms' images.
  std::set<std::string> keep = upstream_of(whole.resolved, accumulations);
  GraphRequest partial = request;
  partial.only = accumulations;
  for (auto& [id, node] : whole.resolved.nodes)
    if (!keep.count(id)) partial.removed_nodes.push_back(id);
  partial.rewrite = [&](texgraph::json& doc) {
    for (auto& id : partial.removed_nodes) doc["nodes"].erase(id);
    doc.erase("outputs");
    if (doc.contains("parameters"))
      for (auto& [name, p] : doc["parameters"].items()) {
        if (!p.contains("bind") || !p["bind"].is_array()) continue;
        texgraph::json kept = texgraph::json::array();
        for (auto& b : p["bind"])
          if (!b.is_string() || keep.count(b.get<std::string>().substr(0, b.get<std::string>().find('.'))))
            kept.push_back(b);
        p["bind"] = kept;
      }
    for (auto& id : accumulations) {
      auto& node = doc["nodes"][id];
      node["type"] = "histogram.partial";
      node["params"]["shard"] = {shard.k, shard.n};
    }
  };
  const LoadedGraph loaded = load_graph(partial);
  const std::filesystem::path dir = loaded.resolved.out_dir;
  texgraph::EvalResult result = evaluator.evaluate(loaded.resolved, options);
  // Checked for every histogram before anything is written, so a refused shard leaves nothing behind.
  for (auto& id : accumulations)
    if (const auto* set = dynamic_cast<const texgraph::PartSet*>(result.value(id, "partial").get()))
      throw texgraph::GraphError(
          {{"--shard", id, "", "",
            "the graph makes " + std::to_string(set->parts.size()) +
                " texture sets (several scratchees); shards merge one texture set: run one sharded graphrun "
                "per scratchee"}});

  std::filesystem::create_directories(dir);
  ShardManifest m;
  m.shard = shard;
  m.identity = identity;
  m.graph = whole.path.string();
  m.version = texgraph::version();
  m.sets = request_sets(request);
  for (auto& id : accumulations) {
    std::ostringstream bytes;
    const texgraph::ValuePtr value = result.value(id, "partial");
    if (!value || !value->serialize(bytes)) throw texgraph::ComputeError(id, "", "no partial sums to write");
    const std::string data = bytes.str();
    ShardPart part{id, shard_stem(shard) + "." + id + ".sums", data.size(),
                   texgraph::hash_bytes(data.data(), data.size()).hex()};
    texgraph::write_file_atomically(dir / part.file, data);
    m.parts.push_back(std::move(part));
  }
  // Last: a manifest on disk means its parts are complete.
  const std::filesystem::path manifest = dir / (shard_stem(shard) + ".json");
  texgraph::write_file_atomically(manifest, manifest_to_json(m).dump(2) + "\n");
  if (!quiet)
    std::fprintf(stderr, "graphrun: shard %zu of %zu: %zu of %zu nodes computed in %.2f s; %s\n", shard.k,
                 shard.n, result.computed_count(), result.nodes.size(), result.total_seconds,
                 manifest.string().c_str());
  return result;
}

LoadedGraph load_merged_graph(const GraphRequest& request, const std::string& dir) {
  const LoadedGraph whole = load_graph(request);
  const std::vector<std::string> accumulations = accumulation_nodes(whole.resolved);
  const std::string identity = shard_identity(whole.resolved, accumulations, whole.path).hex();
  const std::filesystem::path folder = std::filesystem::absolute(dir);
  const std::vector<ShardManifest> shards = read_shard_folder(folder, identity, accumulations);

  GraphRequest merged = request;
  // The outputs as the whole graph has them: with the histograms' inputs gone, their producers would
  // otherwise become outputs of their own.
  if (merged.only.empty()) merged.only = whole.resolved.outputs;
  merged.rewrite = [&](texgraph::json& doc) {
    for (size_t i = 0; i < accumulations.size(); ++i) {
      auto& node = doc["nodes"][accumulations[i]];
      node["type"] = "histogram.merge";
      node.erase("inputs");
      texgraph::json parts = texgraph::json::array();
      texgraph::Hasher digest;
      for (auto& s : shards) {
        parts.push_back((folder / s.parts[i].file).string());
        digest.str(s.parts[i].hash);
      }
      node["params"]["parts"] = parts;
      node["params"]["digest"] = digest.finish().hex();
    }
  };
  return load_graph(merged);
}

}  // namespace graphrun
