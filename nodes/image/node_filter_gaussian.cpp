// filter.gaussian: separable Gaussian smoothing with the box filter's edge modes and island option.
#include <memory>

#include "image/gaussian_filter.h"
#include "image/island_map.h"
#include "image/node_common.h"
#include "texgraph/contacts.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "filter.gaussian";
  s.version = 1;
  s.doc =
      "Separable Gaussian blur (kernel radius ceil(3 sigma), weights normalized to 1). Same edge modes and "
      "island_aware option as filter.box.";
  s.inputs = {{"image", "image", "image to smooth"},
              {"layout", "uvlayout", "the scratchee's UV layout, for island_aware", false}};
  s.outputs = {{"image", "image", "smoothed image, same role and tiles"}};
  s.params = {
      {"sigma", ParamType::Float, 2.0, "standard deviation in texels (0 copies)", 0.0, 1000.0},
      {"edge",
       ParamType::Enum,
       "clamp",
       "beyond the border: clamp, zero, mirror, wrap",
       {},
       {},
       edge_choices()},
      {"island_aware", ParamType::Bool, false,
       "restrict the kernel to the centre texel's UV island (needs 'layout')"},
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const double sigma = p.get_float("sigma");
  const Edge edge = edge_param(p);
  const bool islands = p.get_bool("island_aware");
  auto layout = ctx.input_as<UvLayout>("layout");
  if (islands && !layout) throw NodeError("island_aware", "island_aware needs the 'layout' input connected");
  auto out = std::make_shared<Image>();
  out->role = in->role;
  for (size_t i = 0; i < in->tiles.size(); ++i) {
    const ImageTile& t = in->tiles[i];
    ImageBuffer b;
    if (islands) {
      const IslandMap m = blame(
          "layout", [&] { return rasterize_islands(*layout, t.buffer.width, t.buffer.height, t.udim); });
      b = blame("sigma", [&] { return gaussian_filter(t.buffer, m, sigma, edge); });
    } else {
      b = blame("sigma", [&] { return gaussian_filter(t.buffer, sigma, edge); });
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
