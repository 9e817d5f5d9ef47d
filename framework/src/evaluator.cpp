// The scheduler: Merkle cache keys, a plan from the requested outputs back to the first cache hits,
// then a dependency-counted task graph on oneTBB. Kernels may use TBB inside their node: they run in
// the same arena, so --threads bounds everything and nothing oversubscribes.
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <span>
#include <string_view>
#include <thread>

#include "evaluate_async.h"
#include "logger.h"
#include "port_checks.h"
#include "texgraph/cache.h"
#include "texgraph/contacts.h"
#include "texgraph/evaluate.h"
#include "texgraph/hash.h"
#include "texgraph/part_set.h"
#include "texgraph/registry.h"
#include "warning_list.h"

namespace texgraph {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string human_bytes(double b) {
  return b >= double(1ull << 30) ? fmt::format("{:.2f} GiB", b / double(1ull << 30))
                                 : fmt::format("{:.1f} MiB", b / double(1ull << 20));
}

enum class Status { Skipped, Memory, Disk, Compute };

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

// Per-node lists point into flat arrays owned by evaluate(): a 1,000-node run makes a handful of
// allocations, not several per node (they dominated the time of a fully cached run).
struct NodeState {
  const ResolvedNode* node = nullptr;
  Hash128 key;
  const Hash128* port_keys = nullptr;  // per output port, spec order
  Status status = Status::Skipped;
  std::map<std::string, ValuePtr> values;
  std::span<const size_t> consumers;  // indices of needed nodes that read this one
  std::span<const size_t> deps;       // indices of needed nodes this one reads (each once)
  const size_t* sources = nullptr;    // index of every source, port by port in node->inputs order
  bool is_output = false;
  std::atomic<int> pending{0};
  double seconds = 0;
  bool computed = false;
  std::string source;
  // This node's warnings and those of everything upstream (from its compute or from the cache).
  std::vector<Warning> warnings;
};

// One compute of a node. For a node run once per part (see part_set.h), `part` is the part's index in
// the PartSets on its inputs, and `params` its params with the part's output paths.
class Context final : public ComputeContext {
 public:
  static constexpr size_t kWhole = SIZE_MAX;
  Context(NodeState& self, const std::vector<NodeState*>& all, const EvalOptions& opt, const ResolvedGraph& g,
          const std::atomic<bool>& abort, Cache& cache, const json& params, size_t part = kWhole,
          size_t part_count = 1)
      : self_(self),
        all_(all),
        opt_(opt),
        graph_(g),
        abort_(abort),
        cache_(cache),
        memory_budget_(cache.options().memory_budget_bytes),
        max_memory_(opt.max_memory_bytes > 0 ? opt.max_memory_bytes : default_max_memory()),
        part_(part),
        part_count_(part_count),
        view_(params, self.node->type->spec, self.node->id) {}

  const ParamView& params() const override { return view_; }
  ValuePtr input(const std::string& port) const override {
    auto v = inputs(port);
    return v.empty() ? nullptr : v.front();
  }
  std::vector<ValuePtr> inputs(const std::string& port, bool materialize) const {
    std::vector<ValuePtr> out;
    const size_t* index = self_.sources;
    for (auto& [p, srcs] : self_.node->inputs) {
      if (p != port) {
        index += srcs.size();
        continue;
      }
      for (const Source& s : srcs) {
        auto& src = *all_[*index++];
        auto it = src.values.find(s.port);
        ValuePtr v = it == src.values.end() ? nullptr : it->second;
        if (part_ != kWhole)
          if (auto* set = dynamic_cast<const PartSet*>(v.get())) v = set->parts.at(part_).value;
        if (materialize)
          if (auto* lazy = dynamic_cast<const LazyValue*>(v.get())) v = produce(*lazy, src, s.port);
        out.push_back(std::move(v));
      }
      return out;
    }
    check_input_port(*self_.node->type, port);  // an unconnected optional port, or a mistake
    return out;
  }
  std::vector<ValuePtr> inputs(const std::string& port) const override { return inputs(port, true); }
  ValuePtr input_lazy(const std::string& port) const override {
    auto v = inputs(port, false);
    return v.empty() ? nullptr : v.front();
  }
  uint64_t memory_budget() const override { return max_memory_; }
  // A lazy value that failed to produce (a refusal under this evaluation's --max-memory, say) leaves
  // the memory cache, so a later evaluation with other options makes it afresh.
  ValuePtr produce(const LazyValue& lazy, const NodeState& src, const std::string& port) const {
    try {
      ValuePtr v = lazy.materialize();
      // An empty contact stream is known to be empty only now; its producer left the warning to us.
      if (auto* stream = dynamic_cast<const ContactStream*>(&lazy); stream && stream->when_empty)
        if (auto* c = dynamic_cast<const Contacts*>(v.get()); c && c->size() == 0)
          for (auto& w : stream->when_empty())
            warnings_.push_back({self_.node->id, self_.node->type->spec.type, std::move(w)});
      return v;
    } catch (...) {
      const auto& outs = src.node->type->spec.outputs;
      for (size_t p = 0; p < outs.size(); ++p)
        if (outs[p].name == port) cache_.memory_erase(src.port_keys[p]);
      throw;
    }
  }
  void set_output(const std::string& port, ValuePtr value) override {
    check_output_value(*self_.node->type, port, value.get());
    outputs_[port] = std::move(value);
  }
  void progress(double f) override {
    if (opt_.progress)
      opt_.progress(self_.node->id, part_ == kWhole ? f : (double(part_) + f) / double(part_count_));
  }
  void warn(std::string message) override {
    warnings_.push_back({self_.node->id, self_.node->type->spec.type, std::move(message)});
  }
  bool cancelled() const override {
    return abort_.load(std::memory_order_relaxed) || (opt_.cancel && opt_.cancel->cancelled());
  }
  void check_image_size(const std::string& param, int64_t w, int64_t h, int64_t c) const override {
    if (w <= 0 || h <= 0) throw NodeError(param, fmt::format("image size {}x{} must be positive", w, h));
    // In double: w * h of two huge int64 sizes would overflow before it could be compared.
    const double pixels = double(w) * double(h),
                 bytes = pixels * double(std::max<int64_t>(c, 1)) * sizeof(float);
    const double gib = double(1ull << 30);
    if (w > opt_.max_image_pixels / h)
      throw NodeError(
          param, fmt::format("{}x{} = {:.0f} pixels exceeds the limit of {} pixels per image ({:.1f} GiB "
                             "at {} channels); raise it with --max-pixels",
                             w, h, pixels, opt_.max_image_pixels, bytes / gib, c));
    check_memory(param, bytes, fmt::format("a {}x{}x{} float image", w, h, c), "'" + param + "'");
    if (bytes > double(memory_budget_))
      throw NodeError(param,
                      fmt::format("{}x{}x{} float image needs {}, more than the memory budget for cached "
                                  "values ({})",
                                  w, h, c, human_bytes(bytes), human_bytes(double(memory_budget_))));
  }
  const std::filesystem::path& out_dir() const override { return graph_.out_dir; }

  std::map<std::string, ValuePtr> outputs_;
  mutable std::vector<Warning> warnings_;  // mutable: input() warns for an empty contact stream

 private:
  NodeState& self_;
  const std::vector<NodeState*>& all_;
  const EvalOptions& opt_;
  const ResolvedGraph& graph_;
  const std::atomic<bool>& abort_;
  Cache& cache_;
  uint64_t memory_budget_;  // of the in-memory cache: no single value may be larger
  uint64_t max_memory_;     // --max-memory
  size_t part_, part_count_;
  ParamView view_;
};

// The PartSet on the node's inputs, if any (all of them must be of the same parts).
const PartSet* input_parts(const NodeState& n, const std::vector<NodeState*>& all) {
  const PartSet* parts = nullptr;
  const size_t* index = n.sources;
  for (auto& [port, srcs] : n.node->inputs)
    for (const Source& s : srcs) {
      const NodeState& src = *all[*index++];
      auto it = src.values.find(s.port);
      if (it == src.values.end()) continue;
      auto* set = dynamic_cast<const PartSet*>(it->second.get());
      if (!set) continue;
      if (parts && !parts->same_parts(*set)) {
        auto names = [](const PartSet& p) {
          std::string out;
          for (auto& part : p.parts) out += (out.empty() ? "" : ", ") + part.name;
          return out;
        };
        throw NodeError(port, fmt::format("input '{}' has a value per part of {}, another input per part of "
                                          "{}: they must come from the same parts",
                                          port, names(*set), names(*parts)));
      }
      parts = set;
    }
  return parts;
}

void make_output_folders(const NodeSpec& spec, const json& params, const ResolvedGraph& g) {
  std::filesystem::create_directories(g.out_dir);
  for (auto& p : spec.params)
    if (p.type == ParamType::OutputPath && params.contains(p.name))
      std::filesystem::create_directories(
          std::filesystem::path(params[p.name].get<std::string>()).parent_path());
}

// Runs the node's compute: once, or once per part when its inputs carry PartSets (their outputs are
// then PartSets of the same parts). Returns its outputs; appends its own warnings.
std::map<std::string, ValuePtr> compute_node(NodeState& n, const std::vector<NodeState*>& all,
                                             const EvalOptions& opt, const ResolvedGraph& g,
                                             const std::atomic<bool>& abort, Cache& cache,
                                             std::vector<Warning>& warnings) {
  const NodeSpec& spec = n.node->type->spec;
  auto check_outputs = [&](Context& ctx) {
    for (auto& o : spec.outputs)
      if (!ctx.outputs_.count(o.name) || !ctx.outputs_[o.name])
        throw std::logic_error(fmt::format("{} produced no value on output '{}'", spec.type, o.name));
  };
  const PartSet* parts = input_parts(n, all);
  if (!parts) {
    if (spec.writes_files) make_output_folders(spec, n.node->params, g);
    Context ctx(n, all, opt, g, abort, cache, n.node->params);
    n.node->type->compute(ctx);
    check_outputs(ctx);
    warnings.insert(warnings.end(), ctx.warnings_.begin(), ctx.warnings_.end());
    return std::move(ctx.outputs_);
  }
  std::map<std::string, std::shared_ptr<PartSet>> sets;
  for (auto& o : spec.outputs) sets[o.name] = std::make_shared<PartSet>();
  for (size_t k = 0; k < parts->parts.size(); ++k) {
    const PartSet::Part& part = parts->parts[k];
    json params = n.node->params;
    for (auto& p : spec.params)
      if (p.type == ParamType::OutputPath && params.contains(p.name) && params[p.name].is_string()) {
        const std::filesystem::path path = params[p.name].get<std::string>();
        params[p.name] = (path.parent_path() / part.folder / path.filename()).string();
      }
    if (spec.writes_files) make_output_folders(spec, params, g);
    Context ctx(n, all, opt, g, abort, cache, params, k, parts->parts.size());
    try {
      n.node->type->compute(ctx);
    } catch (const NodeError& e) {
      throw NodeError(e.param(), "part '" + part.name + "': " + e.what());
    }
    check_outputs(ctx);
    for (auto& w : ctx.warnings_) {
      warnings.push_back(w);
      warnings.back().message = "part '" + part.name + "': " + w.message;
    }
    for (auto& o : spec.outputs)
      sets[o.name]->parts.push_back({part.name, part.folder, ctx.outputs_[o.name]});
  }
  std::map<std::string, ValuePtr> out;
  for (auto& [port, set] : sets) out[port] = std::move(set);
  return out;
}

std::string format_node_error(const ResolvedGraph& g, const std::string& node, const std::string& param,
                              const std::string& msg) {
  return Diagnostic{g.file, "", node, param, msg}.format();
}

// --dry-run: the checks nodes make against their inputs (NodeSpec::dry_run_check), with what they
// read computed or loaded in memory; nothing is written to the cache or elsewhere. A check whose
// inputs would need a file written, or a node run per part, is left out.
void run_dry_run_checks(const std::vector<NodeState*>& nodes, const EvalOptions& opt, const ResolvedGraph& g,
                        const std::atomic<bool>& abort, Cache& cache) {
  std::vector<char> upstream(nodes.size(), 0), checked(nodes.size(), 0);
  for (size_t i = nodes.size(); i-- > 0;) {
    if (nodes[i]->node->type->spec.dry_run_check) checked[i] = 1;
    if (checked[i] || upstream[i])
      for (size_t d : nodes[i]->deps) upstream[d] = 1;
  }
  if (std::find(checked.begin(), checked.end(), 1) == checked.end()) return;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (upstream[i] && nodes[i]->node->type->spec.writes_files) return;
  auto fail = [&](const NodeState& n, const NodeError& e) {
    const std::string pointer =
        "/nodes/" + json_pointer_token(n.node->id) + (e.param().empty() ? "" : "/params/" + e.param());
    throw GraphError({Diagnostic{g.file, pointer, n.node->id, e.param(), e.what()}});
  };
  for (size_t i = 0; i < nodes.size(); ++i) {
    NodeState& n = *nodes[i];
    const NodeSpec& spec = n.node->type->spec;
    if (upstream[i]) {
      bool have = !n.values.empty();
      if (!have && spec.cache == CachePolicy::Disk) {
        have = true;
        for (size_t p = 0; p < spec.outputs.size() && have; ++p)
          if (ValuePtr v = cache.disk_load(n.port_keys[p]))
            n.values[spec.outputs[p].name] = v;
          else
            have = false;
      }
      if (!have) try {
          std::vector<Warning> ignored;
          n.values = compute_node(n, nodes, opt, g, abort, cache, ignored);
        } catch (const NodeError& e) {
          fail(n, e);
        }
    }
    if (checked[i] && !input_parts(n, nodes)) {
      Context ctx(n, nodes, opt, g, abort, cache, n.node->params);
      try {
        spec.dry_run_check(ctx);
      } catch (const NodeError& e) {
        fail(n, e);
      }
      append_new(n.warnings, ctx.warnings_);
    }
  }
}

}  // namespace

size_t EvalResult::computed_count() const {
  size_t n = 0;
  for (auto& s : nodes) n += s.computed;
  return n;
}

ValuePtr EvalResult::value(const std::string& node, const std::string& port) const {
  auto it = values.find(node);
  if (it == values.end() || it->second.empty()) return nullptr;
  const std::string* want = &port;
  if (port.empty()) {
    auto m = main_port.find(node);
    if (m == main_port.end()) return it->second.begin()->second;
    want = &m->second;
  }
  auto p = it->second.find(*want);
  return p == it->second.end() ? nullptr : p->second;
}

uint64_t default_max_memory() {
  uint64_t physical = uint64_t(::sysconf(_SC_PHYS_PAGES)) * uint64_t(::sysconf(_SC_PAGE_SIZE));
  // A container's limit (cgroup v2) is what the kernel enforces, when lower.
  if (std::FILE* f = std::fopen("/sys/fs/cgroup/memory.max", "r")) {
    unsigned long long limit = 0;
    if (std::fscanf(f, "%llu", &limit) == 1 && limit > 0 && limit < physical) physical = limit;
    std::fclose(f);
  }
  return physical / 4 * 3;
}

Evaluator::Evaluator(CacheOptions cache) : cache_(std::make_unique<Cache>(std::move(cache))) {}
Evaluator::~Evaluator() = default;
Cache& Evaluator::cache() { return *cache_; }

std::filesystem::path Evaluator::default_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "texgraph";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "texgraph";
  return std::filesystem::temp_directory_path() / "texgraph-cache";
}

EvalResult Evaluator::evaluate(const ResolvedGraph& g, const EvalOptions& opt) {
  if (opt.callbacks_on_calling_thread) return evaluate_delivering_callbacks(*this, g, opt);
  auto t0 = Clock::now();
  Cache& cache = *cache_;

  // 1. The nodes the outputs need, in topological order. Ids are looked up once, through a hash
  // index by position in topo_order: string-keyed trees cost more than the rest of a cached run.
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
  std::unique_ptr<NodeState[]> storage(new NodeState[count]);
  std::vector<NodeState*> nodes;
  nodes.reserve(count);
  std::vector<size_t> index(total, SIZE_MAX);  // topo position -> position in `nodes`
  for (size_t i = 0; i < total; ++i) {
    if (!needed[i]) continue;
    index[i] = nodes.size();
    NodeState* st = &storage[nodes.size()];
    st->node = by_pos[i];
    st->is_output = is_output[i] != 0;
    nodes.push_back(st);
  }

  // 2. Keys: hash(local part, input keys, fingerprints of files read). A Merkle chain.
  // The flat arrays are sized up front, so the pointers and spans into them stay valid.
  std::vector<size_t> sources, deps, consumers(edges), consumer_count(count, 0);
  sources.reserve(edges);
  deps.reserve(edges);
  std::vector<Hash128> port_keys;
  port_keys.reserve(ports);
  for (size_t i = 0; i < nodes.size(); ++i) {
    NodeState& n = *nodes[i];
    Hasher h;
    h.u64(n.node->local_hash_lo).u64(n.node->local_hash_hi);
    n.sources = sources.data() + sources.size();
    size_t deps_begin = deps.size();
    for (auto& [port, srcs] : n.node->inputs) {
      h.str(port).u64(srcs.size());
      for (auto& s : srcs) {
        size_t j = index[topo_pos.at(s.node)];
        sources.push_back(j);
        h.hash(nodes[j]->key).str(s.port);
        if (std::find(deps.begin() + std::ptrdiff_t(deps_begin), deps.end(), j) == deps.end()) {
          deps.push_back(j);
          ++consumer_count[j];
        }
      }
    }
    n.deps = std::span<const size_t>(deps.data() + deps_begin, deps.size() - deps_begin);
    for (auto& f : n.node->input_files) {
      auto fp = fingerprint_file(f);
      h.str(f).u64(fp.size).u64(uint64_t(fp.mtime_ns));
    }
    n.key = h.finish();
    n.port_keys = port_keys.data() + port_keys.size();
    for (auto& o : n.node->type->spec.outputs) port_keys.push_back(Hasher().hash(n.key).str(o.name).finish());
  }
  // Consumers, grouped per node in the order the consumers come (topological).
  {
    std::vector<size_t> fill(count, 0);
    size_t offset = 0;
    for (size_t j = 0; j < count; ++j) {
      fill[j] = offset;
      nodes[j]->consumers = std::span<const size_t>(consumers.data() + offset, consumer_count[j]);
      offset += consumer_count[j];
    }
    for (size_t i = 0; i < count; ++i)
      for (size_t j : nodes[i]->deps) consumers[fill[j]++] = i;
  }

  EvalResult result;
  std::atomic<bool> abort{false};
  std::mutex error_mutex;
  std::exception_ptr first_error;
  bool was_cancelled = false;

  for (int attempt = 0;; ++attempt) {
    // 3. Plan, outputs first: a node is loaded or computed only if an output or a computed consumer needs it.
    for (size_t r = nodes.size(); r-- > 0;) {
      NodeState& n = *nodes[r];
      if (n.computed) continue;  // computed in an earlier attempt: values are in hand
      const NodeSpec& spec = n.node->type->spec;
      bool want = n.is_output;
      for (size_t c : n.consumers) want |= nodes[c]->status == Status::Compute;
      n.values.clear();
      if (!want) {
        n.status = Status::Skipped;
        continue;
      }
      if (spec.cache == CachePolicy::None) {
        n.status = Status::Compute;
        continue;
      }
      bool in_memory = true;
      for (size_t p = 0; p < spec.outputs.size(); ++p) {
        ValuePtr v = cache.memory_get(n.port_keys[p]);
        if (!v) {
          in_memory = false;
          break;
        }
        n.values[spec.outputs[p].name] = v;
      }
      bool on_disk = false;
      if (!in_memory) {
        n.values.clear();
        on_disk = spec.cache == CachePolicy::Disk;
        for (size_t p = 0; p < spec.outputs.size() && on_disk; ++p)
          on_disk = cache.disk_contains(n.port_keys[p]);
      }
      if (spec.writes_files && (in_memory || on_disk)) {
        // A file-writing node is a hit only while the files it wrote are still there, unchanged.
        ValuePtr v = in_memory ? n.values.begin()->second : cache.disk_load(n.port_keys[0]);
        auto files = written_files(v);
        WrittenFiles now;
        now.files = files;
        if (!files.empty() && now.still_on_disk()) {
          n.values[spec.outputs[0].name] = v;
          cache.memory_put(n.port_keys[0], v);
          n.status = Status::Memory;
          n.source = in_memory ? "memory" : "disk";
        } else {
          n.values.clear();
          n.status = Status::Compute;
        }
        continue;
      }
      n.status = in_memory ? Status::Memory : on_disk ? Status::Disk : Status::Compute;
      if (in_memory) n.source = "memory";
    }
    if (opt.dry_run) {
      run_dry_run_checks(nodes, opt, g, abort, cache);
      break;
    }

    // 4. Load disk hits in parallel; a corrupt entry is deleted and the plan is made again.
    std::vector<size_t> loads;
    for (size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i]->status == Status::Disk) loads.push_back(i);
    std::atomic<bool> replan{false};
    tbb::task_arena arena(opt.threads > 0 ? opt.threads : tbb::task_arena::automatic);
    if (!loads.empty())
      arena.execute([&] {
        tbb::parallel_for(size_t(0), loads.size(), [&](size_t k) {
          NodeState& n = *nodes[loads[k]];
          auto t = Clock::now();
          auto& outs = n.node->type->spec.outputs;
          for (size_t p = 0; p < outs.size(); ++p) {
            std::string problem;
            ValuePtr v = cache.disk_load(n.port_keys[p], &problem);
            if (!v) {
              if (!problem.empty())
                logger().warn("cache entry for node '{}' recomputed ({})", n.node->id, problem);
              replan = true;
              return;
            }
            n.values[outs[p].name] = v;
            cache.memory_put(n.port_keys[p], v);
          }
          n.seconds = seconds_since(t);
          n.source = "disk";
        });
      });
    if (replan && attempt < 4) {
      for (auto& n : nodes)
        if (n->status == Status::Disk && n->source == "disk") n->status = Status::Memory;
      continue;  // entries that loaded are now in memory
    }

    // A hit's warnings were cached beside its values (only when there were any).
    for (auto& n : nodes) {
      if (n->status != Status::Memory && n->status != Status::Disk) continue;
      if (n->computed) continue;
      const Hash128 wkey = warnings_key(n->key);
      ValuePtr v = cache.memory_get(wkey);
      if (!v && n->node->type->spec.cache == CachePolicy::Disk && cache.disk_contains(wkey)) {
        v = cache.disk_load(wkey);
        if (v) cache.memory_put(wkey, v);
      }
      if (auto list = std::dynamic_pointer_cast<const WarningList>(v)) n->warnings = list->warnings;
    }

    if (opt.on_node)
      for (auto& n : nodes)
        if (!n->computed && (n->status == Status::Memory || n->status == Status::Disk))
          opt.on_node({NodeEvent::Kind::Finished, n->node->id, n->node->type->spec.type, n->seconds, false,
                       n->source});

    // 5. Compute what is left, as a task graph.
    std::vector<size_t> roots;
    for (size_t i = 0; i < nodes.size(); ++i) {
      NodeState& n = *nodes[i];
      if (n.status != Status::Compute) continue;
      int deps = 0;
      for (size_t d : n.deps) deps += nodes[d]->status == Status::Compute;
      n.pending = deps;
      if (deps == 0) roots.push_back(i);
    }
    tbb::task_group tg;
    std::function<void(size_t)> run = [&](size_t i) {
      NodeState& n = *nodes[i];
      if (abort || (opt.cancel && opt.cancel->cancelled())) return;
      const NodeSpec& spec = n.node->type->spec;
      if (opt.on_node) opt.on_node({NodeEvent::Kind::Started, n.node->id, spec.type, 0, false, ""});
      auto t = Clock::now();
      try {
        std::vector<Warning> own;
        n.values = compute_node(n, nodes, opt, g, abort, cache, own);
        n.seconds = seconds_since(t);
        n.computed = true;
        n.source = "computed";
        for (size_t d : n.deps) append_new(n.warnings, nodes[d]->warnings);
        append_new(n.warnings, own);
        for (auto& w : own) logger().debug("{} ({}) warned: {}", w.node, w.type, w.message);
        if (spec.cache != CachePolicy::None) {
          for (size_t p = 0; p < spec.outputs.size(); ++p) {
            const ValuePtr& v = n.values[spec.outputs[p].name];
            cache.memory_put(n.port_keys[p], v);
            if (spec.cache == CachePolicy::Disk) cache.disk_store(n.port_keys[p], *v);
          }
          if (!n.warnings.empty()) {
            auto list = std::make_shared<WarningList>();
            list->warnings = n.warnings;
            cache.memory_put(warnings_key(n.key), list);
            if (spec.cache == CachePolicy::Disk) cache.disk_store(warnings_key(n.key), *list);
          }
        }
      } catch (const Cancelled&) {
        abort = true;
        return;
      } catch (const NodeError& e) {
        std::lock_guard lock(error_mutex);
        if (!first_error)
          first_error = std::make_exception_ptr(
              ComputeError(n.node->id, e.param(), format_node_error(g, n.node->id, e.param(), e.what())));
        abort = true;
        return;
      } catch (const std::bad_alloc&) {
        // Nodes estimate what they allocate against --max-memory first; this is what slipped past.
        std::lock_guard lock(error_mutex);
        if (!first_error)
          first_error = std::make_exception_ptr(ComputeError(
              n.node->id, "",
              format_node_error(g, n.node->id, "",
                                fmt::format("{} ran out of memory (an allocation was refused by the system); "
                                            "lower the params that size its work, or free memory",
                                            spec.type))));
        abort = true;
        return;
      } catch (const std::exception& e) {
        std::lock_guard lock(error_mutex);
        if (!first_error)
          first_error = std::make_exception_ptr(ComputeError(
              n.node->id, "",
              format_node_error(g, n.node->id, "", fmt::format("{} failed: {}", spec.type, e.what()))));
        abort = true;
        return;
      } catch (...) {  // `throw 42;` in a host's node: reported, never std::terminate
        std::lock_guard lock(error_mutex);
        if (!first_error)
          first_error = std::make_exception_ptr(ComputeError(
              n.node->id, "",
              format_node_error(
                  g, n.node->id, "",
                  fmt::format("{} failed: it threw something that is not a std::exception", spec.type))));
        abort = true;
        return;
      }
      if (opt.on_node)
        opt.on_node({NodeEvent::Kind::Finished, n.node->id, spec.type, n.seconds, true, "computed"});
      for (size_t c : n.consumers) {
        NodeState& cn = *nodes[c];
        if (cn.status == Status::Compute && --cn.pending == 0) tg.run([&run, c] { run(c); });
      }
    };
    if (!roots.empty())
      arena.execute([&] {  // a fully cached run needs no worker at all
        for (size_t r : roots) tg.run([&run, r] { run(r); });
        tg.wait();
      });
    if (first_error) std::rethrow_exception(first_error);
    for (auto& n : nodes) was_cancelled |= n->status == Status::Compute && !n->computed;
    break;
  }
  if (was_cancelled) throw CancelledError();

  result.nodes.reserve(nodes.size());
  for (auto& n : nodes) {
    NodeStats s;
    s.id = n->node->id;
    s.type = n->node->type->spec.type;
    s.seconds = n->seconds;
    s.computed = opt.dry_run ? n->status == Status::Compute : n->computed;
    s.source = opt.dry_run ? (n->status == Status::Compute  ? "would compute"
                              : n->status == Status::Disk   ? "disk"
                              : n->status == Status::Memory ? "memory"
                                                            : "skipped")
                           : (n->source.empty() ? "skipped" : n->source);
    for (auto& o : n->node->type->spec.outputs) {  // spec order: the first output is the main one
      auto it = n->values.find(o.name);
      if (it == n->values.end()) continue;
      s.bytes += it->second->byte_size();
      if (s.summary.empty()) s.summary = it->second->summary();
    }
    result.nodes.push_back(std::move(s));
    append_new(result.warnings, n->warnings);
    if (n->is_output && !opt.dry_run) {
      // Hosts get values, not the promise of one.
      for (auto& [port, v] : n->values) {
        auto produce = [&, port = port](const LazyValue& lazy, const std::string& part) -> ValuePtr {
          try {
            try {
              ValuePtr made = lazy.materialize();
              // An output contact stream nobody consumed: only now is it known to be empty.
              if (auto* stream = dynamic_cast<const ContactStream*>(&lazy); stream && stream->when_empty)
                if (auto* c = dynamic_cast<const Contacts*>(made.get()); c && c->size() == 0) {
                  std::vector<Warning> empty;
                  for (auto& w : stream->when_empty())
                    empty.push_back({n->node->id, n->node->type->spec.type,
                                     part.empty() ? std::move(w) : "part '" + part + "': " + w});
                  append_new(result.warnings, empty);
                }
              return made;
            } catch (...) {  // made afresh by a later evaluation (see Context::produce)
              auto& outs = n->node->type->spec.outputs;
              for (size_t p = 0; p < outs.size(); ++p)
                if (outs[p].name == port) cache.memory_erase(n->port_keys[p]);
              throw;
            }
          } catch (const NodeError& e) {
            throw ComputeError(
                n->node->id, e.param(),
                format_node_error(g, n->node->id, e.param(),
                                  part.empty() ? e.what() : "part '" + part + "': " + e.what()));
          } catch (const std::bad_alloc&) {
            throw ComputeError(n->node->id, "",
                               format_node_error(g, n->node->id, "",
                                                 fmt::format("{} ran out of memory producing '{}'",
                                                             n->node->type->spec.type, port)));
          }
        };
        if (auto* lazy = dynamic_cast<const LazyValue*>(v.get())) {
          v = produce(*lazy, "");
        } else if (auto* set = dynamic_cast<const PartSet*>(v.get())) {
          std::shared_ptr<PartSet> made;
          for (size_t k = 0; k < set->parts.size(); ++k)
            if (auto* element = dynamic_cast<const LazyValue*>(set->parts[k].value.get())) {
              if (!made) made = std::make_shared<PartSet>(*set);
              made->parts[k].value = produce(*element, set->parts[k].name);
            }
          if (made) v = std::move(made);
        }
      }
      result.values[n->node->id] = n->values;
      result.main_port[n->node->id] = n->node->type->spec.outputs.front().name;
    }
  }
  if (!opt.dry_run && cache.disk_enabled() && result.computed_count() > 0) cache.disk_evict();
  result.total_seconds = seconds_since(t0);
  return result;
}

}  // namespace texgraph
