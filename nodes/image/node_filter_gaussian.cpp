// filter.gaussian: separable Gaussian smoothing with the box filter's edge modes and island option.
#include <memory>

#include "image/gaussian_filter.h"
#include "image/node_island_filter.h"

namespace texgraph::imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "filter.gaussian",
      .version = 1,
      .doc =
          "Separable Gaussian blur (kernel radius ceil(3 sigma), weights normalized to 1). Same edge modes "
          "and island_aware option as filter.box.",
      .inputs = {{.name = "image", .type = "image", .doc = "image to smooth"},
                 {.name = "layout",
                  .type = "uvlayout",
                  .doc = "the scratchee's UV layout, for island_aware",
                  .required = false}},
      .outputs = {{.name = "image", .type = "image", .doc = "smoothed image, same role and tiles"}},
      .params = {{.name = "sigma",
                  .type = ParamType::Float,
                  .default_value = 2.0,
                  .doc = "standard deviation in texels (0 copies)",
                  .min = 0.0,
                  .max = 1000.0},
                 {.name = "edge",
                  .type = ParamType::Enum,
                  .default_value = "clamp",
                  .doc = "beyond the border: clamp, zero, mirror, wrap",
                  .choices = choice_names(kEdges)},
                 {.name = "island_aware",
                  .type = ParamType::Bool,
                  .default_value = false,
                  .doc = "restrict the kernel to the centre texel's UV island (needs 'layout')"}},
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const double sigma = p.get_float("sigma");
  const Edge edge = p.get_enum("edge", kEdges);
  const auto layout = island_layout(ctx);
  ctx.set_output("image", map_tiles(ctx, *in, in->role, [&](const ImageTile& t) {
                   if (!layout) return blame("sigma", [&] { return gaussian_filter(t.buffer, sigma, edge); });
                   const IslandMap m = tile_islands(*layout, t);
                   ctx.check_cancelled();
                   return blame("sigma", [&] { return gaussian_filter(t.buffer, m, sigma, edge); });
                 }));
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace texgraph::imaging::nodes
