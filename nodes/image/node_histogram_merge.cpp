// histogram.merge: the histogram of a run split into shards, from the shards' partial sums (graphrun
// --merge-shards rewrites a graph's histogram nodes into these).
#include <fmt/format.h>

#include <fstream>
#include <optional>

#include "image/node_common.h"
#include "image/node_histogram_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "histogram.merge",
      .version = 3,  // 3: 'extremes'
      .doc =
          "A 'histogram' from the partial sums of all shards of its sampled times (files written by graphrun "
          "--shard), merged in the order given: the same bytes as one histogram over all of them. The params "
          "must be those the shards were computed with. " +
          histogram_doc(),
      .outputs = histogram_outputs(),
      .params = histogram_param_specs(
          {{.name = "parts",
            .type = ParamType::StringList,
            .default_value = ParamValue::array(),
            .doc = "the shards' partial-sum files, in shard order"},
           {.name = "digest",
            .type = ParamType::String,
            .default_value = "",
            .doc = "a hash of the parts' content (their paths alone do not key the cache)"}}),
      .check_params = check_auto_resolution,
  };
}

bool same_params(const HistogramParams& a, const HistogramParams& b) {
  return a.width == b.width && a.height == b.height && a.weight == b.weight && a.splat == b.splat &&
         a.direction == b.direction && a.extremes == b.extremes;
}

void compute(ComputeContext& ctx) {
  HistogramParams hp = histogram_params(ctx, false);
  // Resolution "auto" followed the shards' 'size_of' input, which the merge does not have: their sums
  // carry the size.
  const bool size_from_parts = resolution_is_auto(ctx.params());
  const std::vector<std::string> parts = ctx.params().get_strings("parts");
  if (parts.empty()) throw NodeError("parts", "no partial sums to merge");
  std::optional<HistogramAccumulator> total;
  size_t contacts = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    ctx.check_cancelled();
    std::ifstream in(parts[i], std::ios::binary);
    if (!in) throw NodeError("parts", "cannot read " + parts[i]);
    std::shared_ptr<const HistogramPartial> part;
    try {
      part = HistogramPartial::read_partial(in, true, ctx.memory_budget());
    } catch (const std::runtime_error& e) {
      throw NodeError("parts", parts[i] + ": " + e.what());
    }
    if (!total) {
      if (size_from_parts) {
        hp.width = part->accumulator().params().width;
        hp.height = part->accumulator().params().height;
      }
      total.emplace(hp, ctx.memory_budget());
    }
    if (!same_params(part->accumulator().params(), hp))
      throw NodeError("parts", parts[i] + ": summed with other resolution, weight, splat or direction");
    total->merge(part->accumulator());
    contacts += part->contacts();
    ctx.progress(0.9 * double(i + 1) / double(parts.size()));
  }
  if (contacts == 0)
    ctx.warn(fmt::format("no contacts in any of the {} shards: the maps are empty", parts.size()));
  set_histogram_outputs(ctx, *total);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
