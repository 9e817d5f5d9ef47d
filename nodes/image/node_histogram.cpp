// histogram: contacts binned into a texel grid per UDIM tile (thesis figure 3.6), plus the axial
// direction map that pattern.scratches can follow.
#include "image/node_common.h"
#include "image/node_histogram_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "histogram";
  s.version = 5;  // 5: 'extremes'; texel-mode contacts summed per texel
  s.doc = histogram_doc();
  s.inputs = {{"contacts", "contacts", "contacts in the scratchee's UV space"}, histogram_size_of_input()};
  s.outputs = {{"image", "image", "1 channel per tile: the sum of weights (data)"},
               {"direction", "image", "2 channels per tile: sum w cos 2t, sum w sin 2t (data)"}};
  for (PortSpec& port : histogram_extremes_outputs()) s.outputs.push_back(std::move(port));
  s.params = histogram_param_specs();
  s.check_params = check_auto_resolution;
  return s;
}

void compute(ComputeContext& ctx) {
  const HistogramParams hp = histogram_params(ctx, true);
  set_histogram_outputs(ctx, accumulate_contacts(ctx, hp, nullptr)->accumulator());
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
