// filter.gaussian: separable Gaussian smoothing with the box filter's edge modes and island option.
#include <memory>

#include "image/gaussian_filter.h"
#include "image/node_filter_common.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "filter.gaussian",
      .version = 1,
      .doc =
          "Separable Gaussian blur (kernel radius ceil(3 sigma), weights normalized to 1). Same edge modes "
          "and island_aware option as filter.box.",
      .inputs = {{.name = "image", .type = "image", .doc = "image to smooth"},
                 layout_input_spec("the scratchee's UV layout, for island_aware")},
      .outputs = {{.name = "image", .type = "image", .doc = "smoothed image, same role and tiles"}},
      .params = {{.name = "sigma",
                  .type = ParamType::Float,
                  .default_value = 2.0,
                  .doc = "standard deviation in texels (0 copies)",
                  .min = 0.0,
                  .max = 1000.0},
                 edge_param_spec("beyond the border: clamp, zero, mirror, wrap"),
                 island_aware_spec("restrict the kernel to the centre texel's UV island (needs 'layout')")},
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  const double sigma = p.get_float("sigma");
  const Edge edge = p.get_enum("edge", kEdges);
  compute_filter(ctx, [&](const ImageTile& t, const IslandMap* islands) {
    return blame("sigma", [&] {
      return islands ? gaussian_filter(t.buffer, *islands, sigma, edge)
                     : gaussian_filter(t.buffer, sigma, edge);
    });
  });
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
