// bump.desaturate_contrast: the thesis' bump map, made by hand in an editor, as a node.
#include <memory>

#include "image/luminance_contrast.h"
#include "image/node_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "bump.desaturate_contrast",
      .version = 1,
      .doc =
          "Height map from a colour image as the thesis made it in an image editor: desaturate to luminance "
          "(Rec. 709 weights 0.2126, 0.7152, 0.0722), by default of the sRGB-encoded values as an editor "
          "working on the sRGB image does (space = linear: of linear light), then contrast around a pivot "
          "(MaterialX contrast: (L - pivot) * contrast + pivot), clamped to [0, 1]. Light areas are high, "
          "dark areas recede; invert for bright scratches that should be grooves. Output: 1-channel data "
          "image.",
      .inputs = {{.name = "image", .type = "image", .doc = "colour image (the scratched albedo)"}},
      .outputs = {{.name = "image", .type = "image", .doc = "height in [0, 1], 1 channel (data)"}},
      .params =
          {{.name = "contrast",
            .type = ParamType::Float,
            .default_value = 1.5,
            .doc = "contrast amount (1 keeps the luminance)",
            .min = 0.0,
            .max = 100.0},
           {.name = "pivot",
            .type = ParamType::Float,
            .default_value = 0.5,
            .doc = "value that contrast leaves unchanged",
            .min = 0.0,
            .max = 1.0},
           {.name = "space",
            .type = ParamType::Enum,
            .default_value = "srgb",
            .doc = "luminance of the sRGB-encoded values (srgb, the thesis' editor) or of linear light "
                   "(linear); data images are used as they are",
            .choices = choice_names(kLumaSpaces)},
           {.name = "invert", .type = ParamType::Bool, .default_value = false, .doc = "output 1 - height"}},
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const LumaSpace space = p.get_enum("space", kLumaSpaces);
  auto out = std::make_shared<Image>();
  out->role = ImageRole::Data;
  for (const ImageTile& t : in->tiles) {
    out->tiles.push_back({t.udim, blame("image", [&] {
                            return desaturate_contrast(t.buffer, in->role == ImageRole::Color, space,
                                                       float(p.get_float("contrast")),
                                                       float(p.get_float("pivot")), p.get_bool("invert"));
                          })});
    ctx.check_cancelled();
  }
  ctx.set_output("image", out);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
