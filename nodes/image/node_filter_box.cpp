// filter.box: the thesis' smoothing of the grainy histogram, exact and radius-independent in cost.
#include <algorithm>
#include <cmath>
#include <memory>

#include "image/box_filter.h"
#include "image/island_map.h"
#include "image/node_common.h"
#include "texgraph/contacts.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "filter.box";
  s.version = 2;
  s.doc =
      "Mean over a (2 radius + 1) square window (the thesis' box filter). Cost does not depend on the radius "
      "(running sums); sums are exact to float rounding and empty windows give exactly 0. With island_aware "
      "and a 'layout', each texel averages only the window texels of its own UV island (normalized "
      "convolution), so nothing bleeds across islands; texels outside every island are left as they are.";
  s.inputs = {{"image", "image", "image to smooth (any channels, every UDIM tile)"},
              {"layout", "uvlayout",
               "the scratchee's UV layout (proximity.filter's 'layout'), for island_aware", false}};
  s.outputs = {{"image", "image", "smoothed image, same role and tiles"}};
  s.params = {
      {"radius", ParamType::Int, 3, "window half-size in texels (0 copies)", 0.0, 4096.0},
      {"radius_uv", ParamType::Float, 0.0,
       "if > 0: the window half-size in UV units, round(radius_uv * the tile's larger side) texels, "
       "replacing "
       "radius, so the same graph looks the same at any resolution",
       0.0, 1.0},
      {"edge",
       ParamType::Enum,
       "clamp",
       "beyond the border: clamp (repeat the border texel), zero, mirror, wrap (tiling)",
       {},
       {},
       edge_choices()},
      {"island_aware", ParamType::Bool, false,
       "restrict each texel's window to its UV island (needs 'layout')"},
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const double radius_uv = p.get_float("radius_uv");
  const Edge edge = edge_param(p);
  const bool islands = p.get_bool("island_aware");
  auto layout = ctx.input_as<UvLayout>("layout");
  if (islands && !layout) throw NodeError("island_aware", "island_aware needs the 'layout' input connected");
  auto out = std::make_shared<Image>();
  out->role = in->role;
  for (size_t i = 0; i < in->tiles.size(); ++i) {
    const ImageTile& t = in->tiles[i];
    const int r = radius_uv > 0
                      ? int(std::lround(radius_uv * double(std::max(t.buffer.width, t.buffer.height))))
                      : int(p.get_int("radius"));
    ImageBuffer b;
    if (islands) {
      const IslandMap m = blame(
          "layout", [&] { return rasterize_islands(*layout, t.buffer.width, t.buffer.height, t.udim); });
      ctx.check_cancelled();
      b = blame("radius", [&] { return box_filter(t.buffer, m, r, edge); });
    } else {
      b = blame("radius", [&] { return box_filter(t.buffer, r, edge); });
    }
    out->tiles.push_back({t.udim, std::move(b)});
    ctx.check_cancelled();
    ctx.progress(double(i + 1) / double(in->tiles.size()));
  }
  ctx.set_output("image", out);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
