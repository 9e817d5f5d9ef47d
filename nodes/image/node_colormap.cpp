// colormap: scalar image -> RGBA heat map (thesis figure 3.7).
#include <memory>

#include "image/colormap.h"
#include "image/node_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "colormap",
      .version = 2,
      .doc =
          "Heat map of channel 0: t = value / norm clamped to [0, 1]. 'thesis' is the thesis' ramp: red = t, "
          "green = 1 - t, blue = 0; viridis, inferno, magma (Zucker's polynomial fits of matplotlib's maps) "
          "and turbo (Google's polynomial fit) are perceptual maps. Colours are display values: they are "
          "stored decoded to linear light, so an 8-bit PNG written by image.write shows exactly red = "
          "round(255 t). Texels <= 0 are transparent with no colour (0, 0, 0, 0); all others have alpha 1. "
          "norm is shared by all UDIM tiles.",
      .inputs = {{.name = "image", .type = "image", .doc = "scalar image (e.g. the filtered histogram)"},
                 {.name = "mask",
                  .type = "image",
                  .doc = "optional: texels where its channel 0 is <= 0 are transparent (the raw histogram, "
                         "so the heat map is transparent exactly where there was no contact)",
                  .required = false}},
      .outputs = {{.name = "image", .type = "image", .doc = "RGBA heat map (colour, straight alpha)"}},
      .params = {{.name = "map",
                  .type = ParamType::Enum,
                  .default_value = "thesis",
                  .doc = "colour ramp",
                  .choices = choice_names(kColormaps)},
                 {.name = "normalize",
                  .type = ParamType::Enum,
                  .default_value = "max",
                  .doc = "what maps to t = 1: max (the thesis), percentile (of the non-zero texels, robust "
                         "to a few hot texels) or fixed (`value`)",
                  .choices = choice_names(kNormalizations)},
                 {.name = "percentile",
                  .type = ParamType::Float,
                  .default_value = 99.5,
                  .doc = "for normalize = percentile: nearest-rank percentile of the positive texels",
                  .min = 0.0,
                  .max = 100.0},
                 {.name = "value",
                  .type = ParamType::Float,
                  .default_value = 1.0,
                  .doc = "for normalize = fixed: the value shown as t = 1",
                  .min = 0.0}},
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const ColormapName map = p.get_enum("map", kColormaps);
  const Normalize mode = p.get_enum("normalize", kNormalizations);
  if (mode == Normalize::Fixed && !(p.get_float("value") > 0))
    throw NodeError("value", "normalize = fixed needs value > 0");
  std::vector<const ImageBuffer*> tiles;
  for (const ImageTile& t : in->tiles) {
    ctx.check_image_size("image", t.buffer.width, t.buffer.height, 4);
    tiles.push_back(&t.buffer);
  }
  const double norm = normalization(tiles, mode, p.get_float("percentile"), p.get_float("value"));
  auto mask = ctx.input_as<Image>("mask");
  ctx.set_output("image", map_tiles(ctx, *in, ImageRole::Color, [&](const ImageTile& t) {
                   ImageBuffer heat = colormap(t.buffer, map, norm);
                   if (mask) {
                     const ImageBuffer* m = find_tile(*mask, t.udim);
                     if (!m || !apply_contact_mask(heat, *m))
                       throw NodeError("mask", "the mask must have the image's size and UDIM tiles");
                   }
                   return heat;
                 }));
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
