// histogram.partial: the sums of a histogram over one shard of the sampled times, for a run split across
// processes or machines (graphrun --shard rewrites a graph's histogram nodes into these).
#include <fmt/format.h>

#include "image/node_common.h"
#include "image/node_histogram_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "histogram.partial",
      .version = 4,  // 4: 'extremes'; texel-mode contacts summed per texel
      .doc =
          "The exact sums of a 'histogram' over shard K of N of its contact stream's sampled times "
          "(contiguous runs, every sampled time in exactly one shard): histogram.merge of all N gives the "
          "histogram's bytes. What graphrun --shard K/N evaluates in place of each histogram node. " +
          histogram_doc(),
      .inputs = histogram_inputs("a contact stream in the scratchee's UV space"),
      .outputs = {{.name = "partial", .type = "histogram_partial", .doc = "the shard's sums, mergeable"}},
      .params = histogram_param_specs({{.name = "shard",
                                        .type = ParamType::IntPair,
                                        .default_value = ParamValue::array({0, 1}),
                                        .doc = "[K, N]: shard K (0-based) of N",
                                        .min = 0.0,
                                        .max = 1e9}}),
      .check_params =
          [](const ParamView& p) {
            check_auto_resolution(p);
            const auto [k, n] = p.get_int_pair("shard");
            if (n < 1 || k >= n)
              throw NodeError("shard", fmt::format("shard [{}, {}]: K must be below N", k, n));
          },
  };
}

void compute(ComputeContext& ctx) {
  const HistogramParams hp = histogram_params(ctx, true);
  const auto [k, n] = ctx.params().get_int_pair("shard");
  const ValuePtr input = ctx.input_lazy("contacts");
  const auto stream = std::dynamic_pointer_cast<const ContactStream>(input);
  const size_t times = stream ? stream->time_count() : 0;
  const TimeRange range = shard_time_range(times, size_t(k), size_t(n));
  ctx.set_output("partial", accumulate_contacts(ctx, hp, &range));
  ctx.progress(1.0);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
