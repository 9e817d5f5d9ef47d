#include "shard_plan.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace graphrun {

namespace {

texgraph::GraphError folder_error(const std::filesystem::path& file, const std::string& message) {
  return texgraph::GraphError({{file.string(), "", "", "", message}});
}

std::optional<size_t> parse_count(std::string_view s) {
  size_t v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string file_bytes(const std::filesystem::path& p, bool& ok) {
  std::ifstream in(p, std::ios::binary);
  ok = bool(in);
  std::stringstream ss;
  if (ok) ss << in.rdbuf();
  return ss.str();
}

// The output port's value type of a source.
std::string source_type(const texgraph::ResolvedGraph& g, const texgraph::Source& s) {
  auto it = g.nodes.find(s.node);
  if (it == g.nodes.end() || !it->second.type) return "";
  const auto& outs = it->second.type->spec.outputs;
  if (outs.empty()) return "";
  if (s.port.empty()) return outs.front().type;
  for (auto& p : outs)
    if (p.name == s.port) return p.type;
  return "";
}

}  // namespace

std::set<std::string> upstream_of(const texgraph::ResolvedGraph& g, const std::vector<std::string>& roots) {
  std::set<std::string> seen;
  std::vector<std::string> todo(roots.begin(), roots.end());
  while (!todo.empty()) {
    std::string id = todo.back();
    todo.pop_back();
    if (!seen.insert(id).second) continue;
    auto it = g.nodes.find(id);
    if (it == g.nodes.end()) continue;
    for (auto& [port, sources] : it->second.inputs)
      for (auto& s : sources) todo.push_back(s.node);
  }
  return seen;
}

std::optional<ShardSpec> parse_shard_spec(const std::string& text, std::string& error) {
  const size_t slash = text.find('/');
  std::optional<size_t> k, n;
  if (slash != std::string::npos) {
    k = parse_count(std::string_view(text).substr(0, slash));
    n = parse_count(std::string_view(text).substr(slash + 1));
  }
  if (!k || !n) {
    error = fmt::format("--shard {}: expected K/N, shard K (0-based) of N, such as 0/4", text);
    return std::nullopt;
  }
  if (*n < 1 || *n > 100000 || *k >= *n) {
    error = fmt::format("--shard {}: K must be at least 0 and below N, and N between 1 and 100000", text);
    return std::nullopt;
  }
  return ShardSpec{*k, *n};
}

std::vector<std::string> accumulation_nodes(const texgraph::ResolvedGraph& g) {
  std::vector<std::string> out;
  std::vector<texgraph::Diagnostic> problems;
  for (const std::string& id : upstream_of(g, g.outputs)) {
    const texgraph::ResolvedNode& n = g.nodes.at(id);
    const std::string type = n.type ? n.type->spec.type : "";
    if (type == "histogram") {
      out.push_back(id);
      continue;
    }
    for (auto& [port, sources] : n.inputs)
      for (auto& s : sources)
        if (source_type(g, s) == "contacts")
          problems.push_back(
              {g.file, "/nodes/" + texgraph::json_pointer_token(id), id, port,
               fmt::format("node type '{}' takes the contacts of '{}' whole: its result cannot "
                           "be merged from shards (only histogram sums can)",
                           type, s.node)});
  }
  if (out.empty() && problems.empty())
    problems.push_back(
        {g.file, "", "", "", "no histogram among the nodes the outputs need: nothing to split into shards"});
  if (!problems.empty()) throw texgraph::GraphError(problems);
  std::sort(out.begin(), out.end());
  return out;
}

texgraph::Hash128 shard_identity(const texgraph::ResolvedGraph& g,
                                 const std::vector<std::string>& accumulations,
                                 const std::filesystem::path& graph_file) {
  texgraph::Hasher h;
  h.str("texgraph shard identity 1").str(texgraph::version());
  bool ok = false;
  h.str(file_bytes(graph_file, ok));
  const std::set<std::string> upstream = upstream_of(g, accumulations);
  for (const std::string& id : g.topo_order) {
    if (!upstream.count(id)) continue;
    const texgraph::ResolvedNode& n = g.nodes.at(id);
    h.str(id).u64(n.local_key.lo).u64(n.local_key.hi);
    for (auto& [port, sources] : n.inputs) {
      h.str(port).u64(sources.size());
      for (auto& s : sources) h.str(s.node).str(s.port);
    }
    for (auto& file : n.input_files) {
      const std::string bytes = file_bytes(file, ok);
      h.str(file).u64(ok ? 1 : 0).str(bytes);
    }
  }
  return h.finish();
}

std::string shard_stem(const ShardSpec& s) { return fmt::format("shard-{}-of-{}", s.k, s.n); }

std::optional<ShardSpec> shard_of_manifest_name(const std::string& filename) {
  static const std::regex re("shard-([0-9]+)-of-([0-9]+)\\.json");
  std::smatch m;
  if (!std::regex_match(filename, m, re)) return std::nullopt;
  auto k = parse_count(m.str(1)), n = parse_count(m.str(2));
  if (!k || !n || *n < 1 || *k >= *n) return std::nullopt;
  return ShardSpec{*k, *n};
}

texgraph::json manifest_to_json(const ShardManifest& m) {
  texgraph::json parts = texgraph::json::array();
  for (auto& p : m.parts)
    parts.push_back({{"node", p.node}, {"file", p.file}, {"bytes", p.bytes}, {"hash", p.hash}});
  return {{"texgraph_shard", 1}, {"shard", m.shard.k},   {"shards", m.shard.n}, {"identity", m.identity},
          {"graph", m.graph},    {"version", m.version}, {"sets", m.sets},      {"parts", parts}};
}

ShardManifest manifest_from_json(const texgraph::json& j) {
  auto need = [&](const texgraph::json& o, const char* key, bool (texgraph::json::*is)() const noexcept,
                  const char* what) -> const texgraph::json& {
    if (!o.is_object() || !o.contains(key) || !(o[key].*is)())
      throw std::runtime_error(fmt::format("'{}' missing or not {}", key, what));
    return o[key];
  };
  using J = texgraph::json;
  auto count = [&](const texgraph::json& o, const char* key, const char* what) {
    const texgraph::json& v = need(o, key, &J::is_number_integer, what);
    if (v.get<int64_t>() < 0) throw std::runtime_error(fmt::format("'{}' is negative", key));
    return v.get<uint64_t>();
  };
  if (count(j, "texgraph_shard", "a format number") != 1)
    throw std::runtime_error("'texgraph_shard' is a format this runtime does not know");
  ShardManifest m;
  m.shard.k = size_t(count(j, "shard", "a shard index"));
  m.shard.n = size_t(count(j, "shards", "a shard count"));
  if (m.shard.n < 1 || m.shard.k >= m.shard.n) throw std::runtime_error("'shard' is not below 'shards'");
  m.identity = need(j, "identity", &J::is_string, "a string").get<std::string>();
  m.graph = need(j, "graph", &J::is_string, "a string").get<std::string>();
  m.version = need(j, "version", &J::is_string, "a string").get<std::string>();
  for (auto& s : need(j, "sets", &J::is_array, "a list"))
    m.sets.push_back(s.is_string() ? s.get<std::string>() : s.dump());
  for (auto& p : need(j, "parts", &J::is_array, "a list")) {
    ShardPart part;
    part.node = need(p, "node", &J::is_string, "a string").get<std::string>();
    part.file = need(p, "file", &J::is_string, "a string").get<std::string>();
    part.bytes = count(p, "bytes", "a byte count");
    part.hash = need(p, "hash", &J::is_string, "a string").get<std::string>();
    if (std::filesystem::path(part.file).filename().string() != part.file)
      throw std::runtime_error("part file '" + part.file + "' is not a plain file name");
    m.parts.push_back(std::move(part));
  }
  return m;
}

std::vector<ShardManifest> read_shard_folder(const std::filesystem::path& dir, const std::string& identity,
                                             const std::vector<std::string>& accumulations) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw folder_error(dir, "--merge-shards: not a folder");
  std::set<size_t> counts;
  for (auto& e : std::filesystem::directory_iterator(dir, ec))
    if (auto s = shard_of_manifest_name(e.path().filename().string())) counts.insert(s->n);
  if (counts.empty())
    throw folder_error(dir, "--merge-shards: no shard manifests (shard-K-of-N.json) in this folder");
  if (counts.size() > 1)
    throw folder_error(dir, fmt::format("--merge-shards: shards of different splits (N = {}) in one folder; "
                                        "give each split its own folder",
                                        fmt::join(counts, ", ")));
  const size_t n = *counts.begin();
  std::vector<ShardManifest> out;
  for (size_t k = 0; k < n; ++k) {
    const std::filesystem::path file = dir / (shard_stem({k, n}) + ".json");
    bool ok = false;
    const std::string text = file_bytes(file, ok);
    if (!ok)
      throw folder_error(file,
                         fmt::format("shard {} of {} is missing (not written, or its task failed)", k, n));
    ShardManifest m;
    try {
      m = manifest_from_json(texgraph::json::parse(text));
    } catch (const std::exception& e) {
      throw folder_error(file, std::string("corrupt shard manifest: ") + e.what());
    }
    if (m.shard.k != k || m.shard.n != n)
      throw folder_error(file,
                         fmt::format("says it is shard {} of {}, not {} of {}", m.shard.k, m.shard.n, k, n));
    if (m.identity != identity)
      throw folder_error(file,
                         fmt::format("computed from other inputs than this run's (graph, parameters, --set "
                                     "values, scene files or texgraph version): identity {}, expected {}",
                                     m.identity, identity));
    std::vector<std::string> nodes;
    for (auto& p : m.parts) nodes.push_back(p.node);
    if (nodes != accumulations)
      throw folder_error(file, fmt::format("holds sums of nodes [{}], this graph accumulates [{}]",
                                           fmt::join(nodes, ", "), fmt::join(accumulations, ", ")));
    for (auto& p : m.parts) {
      const std::filesystem::path part = dir / p.file;
      const std::string bytes = file_bytes(part, ok);
      if (!ok)
        throw folder_error(part,
                           fmt::format("missing: the sums of node '{}' for shard {} of {}", p.node, k, n));
      if (bytes.size() != p.bytes)
        throw folder_error(part, fmt::format("truncated or overwritten: {} bytes, its manifest says {}",
                                             bytes.size(), p.bytes));
      if (texgraph::hash_bytes(bytes.data(), bytes.size()).hex() != p.hash)
        throw folder_error(part, "corrupt: its content does not match the hash in its manifest");
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace graphrun
