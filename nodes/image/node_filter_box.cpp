// filter.box: the thesis' smoothing of the grainy histogram, exact and radius-independent in cost.
#include <algorithm>
#include <cmath>
#include <memory>

#include "image/box_filter.h"
#include "image/node_filter_common.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "filter.box",
      .version = 2,
      .doc =
          "Mean over a (2 radius + 1) square window (the thesis' box filter). Cost does not depend on the "
          "radius (running sums); sums are exact to float rounding and empty windows give exactly 0. With "
          "island_aware and a 'layout', each texel averages only the window texels of its own UV island "
          "(normalized convolution), so nothing bleeds across islands; texels outside every island are left "
          "as they are.",
      .inputs = {{.name = "image", .type = "image", .doc = "image to smooth (any channels, every UDIM tile)"},
                 layout_input_spec(
                     "the scratchee's UV layout (proximity.filter's 'layout'), for island_aware")},
      .outputs = {{.name = "image", .type = "image", .doc = "smoothed image, same role and tiles"}},
      .params = {{.name = "radius",
                  .type = ParamType::Int,
                  .default_value = 3,
                  .doc = "window half-size in texels (0 copies)",
                  .min = 0.0,
                  .max = 4096.0},
                 {.name = "radius_uv",
                  .type = ParamType::Float,
                  .default_value = 0.0,
                  .doc = "if > 0: the window half-size in UV units, round(radius_uv * the tile's larger "
                         "side) texels, replacing radius, so the same graph looks the same at any resolution",
                  .min = 0.0,
                  .max = 1.0},
                 edge_param_spec(
                     "beyond the border: clamp (repeat the border texel), zero, mirror, wrap (tiling)"),
                 island_aware_spec("restrict each texel's window to its UV island (needs 'layout')")},
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  const double radius_uv = p.get_float("radius_uv");
  const Edge edge = p.get_enum("edge", kEdges);
  compute_filter(ctx, [&](const ImageTile& t, const IslandMap* islands) {
    const int r = radius_uv > 0
                      ? int(std::lround(radius_uv * double(std::max(t.buffer.width, t.buffer.height))))
                      : int(p.get_int("radius"));
    return blame("radius", [&] {
      return islands ? box_filter(t.buffer, *islands, r, edge) : box_filter(t.buffer, r, edge);
    });
  });
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
