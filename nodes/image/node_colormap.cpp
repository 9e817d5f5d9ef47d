// colormap: scalar image -> RGBA heat map (thesis figure 3.7).
#include <memory>

#include "image/colormap.h"
#include "image/node_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "colormap";
  s.version = 2;
  s.doc =
      "Heat map of channel 0: t = value / norm clamped to [0, 1]. 'thesis' is the thesis' ramp: red = t, "
      "green = 1 - t, blue = 0; viridis, inferno, magma (Zucker's polynomial fits of matplotlib's maps) and "
      "turbo (Google's polynomial fit) are perceptual maps. Colours are display values: they are stored "
      "decoded to linear light, so an 8-bit PNG written by image.write shows exactly red = round(255 t). "
      "Texels <= 0 are transparent with no colour (0, 0, 0, 0); all others have alpha 1. norm is shared by "
      "all UDIM tiles.";
  s.inputs = {
      {"image", "image", "scalar image (e.g. the filtered histogram)"},
      {"mask", "image",
       "optional: texels where its channel 0 is <= 0 are transparent (the raw histogram, so the heat map "
       "is transparent exactly where there was no contact)",
       false}};
  s.outputs = {{"image", "image", "RGBA heat map (colour, straight alpha)"}};
  s.params = {
      {"map",
       ParamType::Enum,
       "thesis",
       "colour ramp",
       {},
       {},
       {"thesis", "viridis", "inferno", "magma", "turbo"}},
      {"normalize",
       ParamType::Enum,
       "max",
       "what maps to t = 1: max (the thesis), percentile (of the non-zero texels, "
       "robust to a few hot texels) or fixed (`value`)",
       {},
       {},
       {"max", "percentile", "fixed"}},
      {"percentile", ParamType::Float, 99.5,
       "for normalize = percentile: nearest-rank percentile of the positive texels", 0.0, 100.0},
      {"value", ParamType::Float, 1.0, "for normalize = fixed: the value shown as t = 1", 0.0, {}},
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  ColormapName map;
  Normalize mode;
  if (!parse_colormap(p.get_string("map"), map))
    throw NodeError("map", "unknown map '" + p.get_string("map") + "'");
  if (!parse_normalize(p.get_string("normalize"), mode))
    throw NodeError("normalize", "unknown normalize '" + p.get_string("normalize") + "'");
  if (mode == Normalize::Fixed && !(p.get_float("value") > 0))
    throw NodeError("value", "normalize = fixed needs value > 0");
  std::vector<const ImageBuffer*> tiles;
  for (const ImageTile& t : in->tiles) {
    ctx.check_image_size("image", t.buffer.width, t.buffer.height, 4);
    tiles.push_back(&t.buffer);
  }
  const double norm = normalization(tiles, mode, p.get_float("percentile"), p.get_float("value"));
  auto out = std::make_shared<Image>();
  out->role = ImageRole::Color;
  auto mask = ctx.input_as<Image>("mask");
  for (size_t i = 0; i < in->tiles.size(); ++i) {
    out->tiles.push_back({in->tiles[i].udim, colormap(in->tiles[i].buffer, map, norm)});
    if (mask) {
      const ImageBuffer* m = nullptr;
      for (const ImageTile& t : mask->tiles)
        if (t.udim == in->tiles[i].udim) m = &t.buffer;
      if (!m || !apply_contact_mask(out->tiles.back().buffer, *m))
        throw NodeError("mask", "the mask must have the image's size and UDIM tiles");
    }
    ctx.check_cancelled();
    ctx.progress(double(i + 1) / double(in->tiles.size()));
  }
  ctx.set_output("image", out);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
