// histogram: contacts binned into a texel grid per UDIM tile (thesis figure 3.6), plus the axial
// direction map that pattern.scratches can follow.
#include "image/node_common.h"
#include "image/node_histogram_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "histogram",
      .version = 5,  // 5: 'extremes'; texel-mode contacts summed per texel
      .doc = histogram_doc(),
      .inputs = histogram_inputs("contacts in the scratchee's UV space"),
      .outputs = histogram_outputs(),
      .params = histogram_param_specs(),
      .check_params = check_auto_resolution,
  };
}

void compute(ComputeContext& ctx) {
  const HistogramParams hp = histogram_params(ctx, true);
  set_histogram_outputs(ctx, accumulate_contacts(ctx, hp, nullptr)->accumulator());
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
