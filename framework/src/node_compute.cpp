#include "node_compute.h"

#include <fmt/format.h>

#include <algorithm>

#include "port_checks.h"
#include "texgraph/part_set.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

std::string human_bytes(double b) {
  return b >= double(1ull << 30) ? fmt::format("{:.2f} GiB", b / double(1ull << 30))
                                 : fmt::format("{:.1f} MiB", b / double(1ull << 20));
}

void make_output_folders(const NodeSpec& spec, const ParamValue& params, const ResolvedGraph& g) {
  std::filesystem::create_directories(g.out_dir);
  for (auto& p : spec.params)
    if (p.type == ParamType::OutputPath && params.contains(p.name))
      std::filesystem::create_directories(
          std::filesystem::path(params[p.name].get<std::string>()).parent_path());
}

}  // namespace

NodeComputeContext::NodeComputeContext(EvalNode& self, const EvalNodes& all, EvalRun& run,
                                       const ParamValue& params, size_t part, size_t part_count)
    : self_(self),
      all_(all),
      run_(run),
      memory_budget_(run.cache.options().memory_budget_bytes),
      max_memory_(run.options.max_memory_bytes > 0 ? run.options.max_memory_bytes : default_max_memory()),
      part_(part),
      part_count_(part_count),
      view_(params, self.node->type->spec, self.node->id) {}

ValuePtr NodeComputeContext::input(const std::string& port) const {
  auto v = inputs(port);
  return v.empty() ? nullptr : v.front();
}

ValuePtr NodeComputeContext::input_lazy(const std::string& port) const {
  auto v = inputs(port, false);
  return v.empty() ? nullptr : v.front();
}

std::vector<ValuePtr> NodeComputeContext::inputs(const std::string& port, bool materialize) const {
  std::vector<ValuePtr> out;
  const size_t* index = self_.sources;
  for (auto& [p, srcs] : self_.node->inputs) {
    if (p != port) {
      index += srcs.size();
      continue;
    }
    for (const Source& s : srcs) {
      const EvalNode& src = all_[*index++];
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

// A lazy value that failed to produce (a refusal under this evaluation's --max-memory, say) leaves
// the memory cache, so a later evaluation with other options makes it afresh.
ValuePtr NodeComputeContext::produce(const LazyValue& lazy, const EvalNode& src,
                                     const std::string& port) const {
  try {
    ValuePtr v = lazy.materialize();
    // What only making the value tells (an empty stream, say); its producer left the warning to us.
    if (v)
      for (auto& w : lazy.warnings_about(*v))
        warnings_.push_back({self_.node->id, self_.node->type->spec.type, std::move(w)});
    return v;
  } catch (...) {
    const auto& outs = src.node->type->spec.outputs;
    for (size_t p = 0; p < outs.size(); ++p)
      if (outs[p].name == port) run_.cache.memory_erase(src.port_keys[p]);
    throw;
  }
}

void NodeComputeContext::set_output(const std::string& port, ValuePtr value) {
  check_output_value(*self_.node->type, port, value.get());
  outputs_[port] = std::move(value);
}

void NodeComputeContext::progress(double f) {
  if (run_.options.progress)
    run_.options.progress(self_.node->id, part_ == kWhole ? f : (double(part_) + f) / double(part_count_));
}

void NodeComputeContext::warn(std::string message) {
  warnings_.push_back({self_.node->id, self_.node->type->spec.type, std::move(message)});
}

void NodeComputeContext::check_image_size(const std::string& param, int64_t w, int64_t h, int64_t c) const {
  if (w <= 0 || h <= 0) throw NodeError(param, fmt::format("image size {}x{} must be positive", w, h));
  // In double: w * h of two huge int64 sizes would overflow before it could be compared.
  const double pixels = double(w) * double(h),
               bytes = pixels * double(std::max<int64_t>(c, 1)) * sizeof(float);
  const double gib = double(1ull << 30);
  const int64_t max_pixels = run_.options.max_image_pixels;
  if (w > max_pixels / h)
    throw NodeError(param,
                    fmt::format("{}x{} = {:.0f} pixels exceeds the limit of {} pixels per image ({:.1f} GiB "
                                "at {} channels); raise it with --max-pixels",
                                w, h, pixels, max_pixels, bytes / gib, c));
  check_memory(param, bytes, fmt::format("a {}x{}x{} float image", w, h, c), "'" + param + "'");
  if (bytes > double(memory_budget_))
    throw NodeError(param,
                    fmt::format("{}x{}x{} float image needs {}, more than the memory budget for cached "
                                "values ({})",
                                w, h, c, human_bytes(bytes), human_bytes(double(memory_budget_))));
}

const PartSet* input_parts(const EvalNode& n, const EvalNodes& all) {
  const PartSet* parts = nullptr;
  const size_t* index = n.sources;
  for (auto& [port, srcs] : n.node->inputs)
    for (const Source& s : srcs) {
      const EvalNode& src = all[*index++];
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

std::map<std::string, ValuePtr> compute_node(EvalNode& n, const EvalNodes& all, EvalRun& run,
                                             std::vector<Warning>& warnings) {
  const NodeSpec& spec = n.node->type->spec;
  auto check_outputs = [&](NodeComputeContext& ctx) {
    for (auto& o : spec.outputs)
      if (!ctx.outputs_.count(o.name) || !ctx.outputs_[o.name])
        throw std::logic_error(fmt::format("{} produced no value on output '{}'", spec.type, o.name));
  };
  const PartSet* parts = input_parts(n, all);
  if (!parts) {
    if (spec.writes_files) make_output_folders(spec, n.node->params, run.graph);
    NodeComputeContext ctx(n, all, run, n.node->params);
    n.node->type->compute(ctx);
    check_outputs(ctx);
    warnings.insert(warnings.end(), ctx.warnings_.begin(), ctx.warnings_.end());
    return std::move(ctx.outputs_);
  }
  std::map<std::string, std::shared_ptr<PartSet>> sets;
  for (auto& o : spec.outputs) sets[o.name] = std::make_shared<PartSet>();
  for (size_t k = 0; k < parts->parts.size(); ++k) {
    const PartSet::Part& part = parts->parts[k];
    ParamValue params = n.node->params;
    for (auto& p : spec.params)
      if (p.type == ParamType::OutputPath && params.contains(p.name) && params[p.name].is_string()) {
        const std::filesystem::path path = params[p.name].get<std::string>();
        params[p.name] = (path.parent_path() / part.folder / path.filename()).string();
      }
    if (spec.writes_files) make_output_folders(spec, params, run.graph);
    NodeComputeContext ctx(n, all, run, params, k, parts->parts.size());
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

TEXGRAPH_END_NAMESPACE  // namespace texgraph
