// The nodes an evaluation needs. Ids are looked up once, through a hash index by position in
// topo_order: string-keyed trees cost more than the rest of a cached run.
#include "eval_nodes.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

// Node id -> position in a list of ids, by open addressing over views of the list's own strings.
class IdIndex {
 public:
  explicit IdIndex(const std::vector<std::string>& ids) : ids_(ids) {
    size_t capacity = 16;
    while (capacity < 2 * ids.size()) capacity <<= 1;
    mask_ = capacity - 1;
    slots_.assign(capacity, kEmpty);
    for (size_t i = 0; i < ids.size(); ++i) {
      size_t h = hash(ids[i]) & mask_;
      while (slots_[h] != kEmpty) h = (h + 1) & mask_;
      slots_[h] = i;
    }
  }
  size_t at(std::string_view id) const {
    for (size_t h = hash(id) & mask_;; h = (h + 1) & mask_) {
      size_t i = slots_[h];
      if (i == kEmpty) throw std::out_of_range("no node '" + std::string(id) + "' in the resolved graph");
      if (ids_[i] == id) return i;
    }
  }

 private:
  static constexpr size_t kEmpty = SIZE_MAX;
  static size_t hash(std::string_view s) {  // FNV-1a: ids are short
    uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    return size_t(h ^ (h >> 29));
  }
  const std::vector<std::string>& ids_;
  std::vector<size_t> slots_;
  size_t mask_ = 0;
};

}  // namespace

EvalNodes collect_needed_nodes(const ResolvedGraph& g) {
  const size_t total = g.topo_order.size();
  const IdIndex topo_pos(g.topo_order);
  std::vector<const ResolvedNode*> by_pos(total, nullptr);
  for (auto& [id, rn] : g.nodes) by_pos[topo_pos.at(id)] = &rn;
  std::vector<char> needed(total, 0), is_output(total, 0);
  {
    std::vector<size_t> stack;
    for (auto& o : g.outputs) {
      size_t i = topo_pos.at(o);
      is_output[i] = 1;
      stack.push_back(i);
    }
    while (!stack.empty()) {
      size_t i = stack.back();
      stack.pop_back();
      if (needed[i]) continue;
      needed[i] = 1;
      for (auto& [_, srcs] : by_pos[i]->inputs)
        for (auto& s : srcs) stack.push_back(topo_pos.at(s.node));
    }
  }
  size_t count = 0, edges = 0, ports = 0;
  for (size_t i = 0; i < total; ++i) {
    if (!needed[i]) continue;
    ++count;
    for (auto& [_, srcs] : by_pos[i]->inputs) edges += srcs.size();
    ports += by_pos[i]->type->spec.outputs.size();
  }
  EvalNodes out;
  out.storage.reset(new EvalNode[count]);
  out.list.reserve(count);
  std::vector<size_t> index(total, SIZE_MAX);  // topo position -> position in `list`
  for (size_t i = 0; i < total; ++i) {
    if (!needed[i]) continue;
    index[i] = out.list.size();
    EvalNode* n = &out.storage[out.list.size()];
    n->node = by_pos[i];
    n->is_output = is_output[i] != 0;
    out.list.push_back(n);
  }

  out.sources.reserve(edges);
  out.deps.reserve(edges);
  out.consumers.assign(edges, 0);
  out.port_keys.reserve(ports);
  std::vector<size_t> consumer_count(count, 0);
  for (EvalNode* n : out.list) {
    n->sources = out.sources.data() + out.sources.size();
    const size_t deps_begin = out.deps.size();
    for (auto& [port, srcs] : n->node->inputs)
      for (auto& s : srcs) {
        const size_t j = index[topo_pos.at(s.node)];
        out.sources.push_back(j);
        if (std::find(out.deps.begin() + std::ptrdiff_t(deps_begin), out.deps.end(), j) == out.deps.end()) {
          out.deps.push_back(j);
          ++consumer_count[j];
        }
      }
    n->deps = std::span<const size_t>(out.deps.data() + deps_begin, out.deps.size() - deps_begin);
  }
  // Consumers, grouped per node in the order the consumers come (topological).
  std::vector<size_t> fill(count, 0);
  size_t offset = 0;
  for (size_t j = 0; j < count; ++j) {
    fill[j] = offset;
    out.list[j]->consumers = std::span<const size_t>(out.consumers.data() + offset, consumer_count[j]);
    offset += consumer_count[j];
  }
  for (size_t i = 0; i < count; ++i)
    for (size_t j : out.list[i]->deps) out.consumers[fill[j]++] = i;
  return out;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
