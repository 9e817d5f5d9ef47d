#pragma once
// One node's compute, through the ComputeContext it sees: its params, its sources' values (a
// PartSet's element for a node run per part, a LazyValue materialized on demand), its outputs and
// warnings, and the evaluation's limits.
#include <map>
#include <string>
#include <vector>

#include "eval_nodes.h"
#include "texgraph/node.h"
#include "texgraph/part_set.h"

TEXGRAPH_BEGIN_NAMESPACE

// One compute of a node. For a node run once per part (see part_set.h), `part` is the part's index in
// the PartSets on its inputs, and `params` its params with the part's output paths.
class NodeComputeContext final : public ComputeContext {
 public:
  static constexpr size_t kWhole = SIZE_MAX;
  NodeComputeContext(EvalNode& self, const EvalNodes& all, EvalRun& run, const ParamValue& params,
                     size_t part = kWhole, size_t part_count = 1);

  const ParamView& params() const override { return view_; }
  ValuePtr input(const std::string& port) const override;
  std::vector<ValuePtr> inputs(const std::string& port) const override { return inputs(port, true); }
  ValuePtr input_lazy(const std::string& port) const override;
  uint64_t memory_budget() const override { return max_memory_; }
  void set_output(const std::string& port, ValuePtr value) override;
  void progress(double f) override;
  void warn(std::string message) override;
  bool cancelled() const override { return run_.cancel_requested(); }
  void check_image_size(const std::string& param, int64_t w, int64_t h, int64_t c) const override;
  const std::filesystem::path& out_dir() const override { return run_.graph.out_dir; }

  std::map<std::string, ValuePtr> outputs_;
  mutable std::vector<Warning> warnings_;  // mutable: input() warns for an empty contact stream

 private:
  std::vector<ValuePtr> inputs(const std::string& port, bool materialize) const;
  ValuePtr produce(const LazyValue& lazy, const EvalNode& src, const std::string& port) const;

  EvalNode& self_;
  const EvalNodes& all_;
  EvalRun& run_;
  uint64_t memory_budget_;  // of the in-memory cache: no single value may be larger
  uint64_t max_memory_;     // --max-memory
  size_t part_, part_count_;
  ParamView view_;
};

// The PartSet on the node's inputs, if any (all of them must be of the same parts).
const PartSet* input_parts(const EvalNode& n, const EvalNodes& all);

// Runs the node's compute: once, or once per part when its inputs carry PartSets (their outputs are
// then PartSets of the same parts). Returns its outputs; appends its own warnings.
std::map<std::string, ValuePtr> compute_node(EvalNode& n, const EvalNodes& all, EvalRun& run,
                                             std::vector<Warning>& warnings);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
