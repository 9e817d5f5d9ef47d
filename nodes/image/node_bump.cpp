// bump.desaturate_contrast: the thesis' bump map, made by hand in an editor, as a node.
#include <memory>

#include "image/luminance_contrast.h"
#include "image/node_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "bump.desaturate_contrast";
  s.version = 1;
  s.doc =
      "Height map from a colour image as the thesis made it in an image editor: desaturate to luminance "
      "(Rec. 709 weights 0.2126, 0.7152, 0.0722), by default of the sRGB-encoded values as an editor working "
      "on the sRGB image does (space = linear: of linear light), then contrast around a pivot "
      "(MaterialX contrast: (L - pivot) * contrast + pivot), clamped to [0, 1]. Light areas are high, dark "
      "areas recede; invert for bright scratches that should be grooves. Output: 1-channel data image.";
  s.inputs = {{"image", "image", "colour image (the scratched albedo)"}};
  s.outputs = {{"image", "image", "height in [0, 1], 1 channel (data)"}};
  s.params = {
      {"contrast", ParamType::Float, 1.5, "contrast amount (1 keeps the luminance)", 0.0, 100.0},
      {"pivot", ParamType::Float, 0.5, "value that contrast leaves unchanged", 0.0, 1.0},
      {"space",
       ParamType::Enum,
       "srgb",
       "luminance of the sRGB-encoded values (srgb, the thesis' editor) or of linear "
       "light (linear); data images are used as they are",
       {},
       {},
       {"srgb", "linear"}},
      {"invert", ParamType::Bool, false, "output 1 - height"},
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const LumaSpace space = p.get_string("space") == "linear" ? LumaSpace::Linear : LumaSpace::Srgb;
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
