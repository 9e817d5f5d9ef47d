// composite.over: the thesis' scratch blend (figure 3.8) with a mask, or a general alpha-over without.
#include <memory>

#include "image/node_common.h"
#include "image/over.h"
#include "image/resample.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "composite.over",
      .version = 1,
      .doc =
          "Alpha-over of 'fg' onto 'bg' in linear light. With a 'mask' (the heat map) it is the thesis' "
          "scratch blend: fg's alpha is min(mask red + padding, 1) (times fg's own alpha, if it has one), 0 "
          "where the heat map is empty (red and green 0, or alpha 0); red is the heat map's display value "
          "(value / max), read from a colour mask through the sRGB curve. Then C_o = C_a a_a + C_b a_b (1 - "
          "a_a), a_o = a_a + a_b (1 - a_a), straight alpha. Without a mask: Porter-Duff over of straight or "
          "premultiplied images (e.g. the heat map over the base texture, the thesis' preview). The result "
          "has bg's size, tiles and role; an opaque bg gives an opaque result. fg and mask of another size "
          "are resampled (bilinear) unless resize = false.",
      .inputs = {{.name = "fg",
                  .type = "image",
                  .doc = "the image on top (the scratches, or the heat map for a preview)"},
                 {.name = "bg", .type = "image", .doc = "the image below (the base texture)"},
                 {.name = "mask",
                  .type = "image",
                  .doc = "heat map whose red drives fg's alpha (the thesis' blend)",
                  .required = false}},
      .outputs = {{.name = "image", .type = "image", .doc = "the composite"}},
      .params = {{.name = "padding",
                  .type = ParamType::Float,
                  .default_value = 0.2,
                  .doc = "added to the mask's red before it becomes alpha: higher = more opaque scratches",
                  .min = 0.0,
                  .max = 1.0},
                 {.name = "mode",
                  .type = ParamType::Enum,
                  .default_value = "straight",
                  .doc = "how colours relate to alpha without a mask: straight (PNG) or premultiplied (EXR); "
                         "the masked blend is always straight",
                  .choices = choice_names(kAlphaModes)},
                 {.name = "resize",
                  .type = ParamType::Bool,
                  .default_value = true,
                  .doc = "resample fg and mask to bg's size when they differ (false: refuse)"}},
  };
}

// `img`'s tile for `udim`: the same udim, else its only tile; null if it has neither.
const ImageBuffer* matching_tile(const Image& img, int udim) {
  if (const ImageBuffer* b = find_tile(img, udim)) return b;
  return img.tiles.size() == 1 ? &img.tiles[0].buffer : nullptr;
}

// `b` at bg's size: `b` itself, or a resampled copy held in `resized` (no copy of a 16 MiB map that fits).
const ImageBuffer& fit(const ImageBuffer& b, const ImageBuffer& bg, bool allow, const char* what,
                       ImageBuffer& resized) {
  if (b.width == bg.width && b.height == bg.height) return b;
  if (!allow)
    throw NodeError("resize", std::string(what) + " is " + size_text(b) + " but bg is " + size_text(bg) +
                                  "; set resize = true to resample it");
  resized = resize(b, bg.width, bg.height);
  return resized;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto fg = image_input(ctx, "fg"), bg = image_input(ctx, "bg"), mask = image_input(ctx, "mask", false);
  const float padding = float(p.get_float("padding"));
  const AlphaMode mode = p.get_enum("mode", kAlphaModes);
  const bool allow = p.get_bool("resize");
  if (mask && mode == AlphaMode::Premultiplied)
    throw NodeError("mode", "the masked (thesis) blend works on straight alpha; use mode = straight");
  ctx.set_output("image", map_tiles(ctx, *bg, bg->role, [&](const ImageTile& bt) {
                   ctx.check_image_size("bg", bt.buffer.width, bt.buffer.height, 4);
                   const ImageBuffer* f = matching_tile(*fg, bt.udim);
                   if (!f)
                     throw NodeError("fg", "has no tile " + std::to_string(bt.udim) + " to put over bg's");
                   ImageBuffer fg_resized, mask_resized;
                   const ImageBuffer& fgb = fit(*f, bt.buffer, allow, "fg", fg_resized);
                   if (!mask) return blame("fg", [&] { return over(fgb, bt.buffer, mode); });
                   const ImageBuffer* m = find_tile(*mask, bt.udim);
                   // No heat map for this tile: nothing is scratched there.
                   if (!m) mask_resized = ImageBuffer(bt.buffer.width, bt.buffer.height, 1, 0.f);
                   const ImageBuffer& mb = m ? fit(*m, bt.buffer, allow, "mask", mask_resized) : mask_resized;
                   return blame("fg", [&] {
                     return over_masked(fgb, bt.buffer, mb, m && mask->role == ImageRole::Color, padding);
                   });
                 }));
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
