// normal.from_height: tangent-space normal map from a height map.
#include <memory>

#include "image/node_common.h"
#include "image/normal_map.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "normal.from_height",
      .version = 2,
      .doc =
          "Tangent-space normal map of channel 0 of a height map: n = normalize(-strength dh/dx, -strength "
          "dh/dy, 1) with slopes per texel, x to the right and y up the image (+V). A height ramp of "
          "1/strength per texel tilts the normal 45 degrees. convention = opengl has +Y up (green = up, "
          "glTF/Blender), directx flips green. Output RGB data image n * 0.5 + 0.5.",
      .inputs = {{.name = "image", .type = "image", .doc = "height map (channel 0 is used)"}},
      .outputs = {{.name = "image", .type = "image", .doc = "normal map, 3 channels (data)"}},
      .params = {{.name = "strength",
                  .type = ParamType::Float,
                  .default_value = 2.0,
                  .doc = "slope multiplier",
                  .min = 0.0,
                  .max = 1000.0},
                 {.name = "reference_width",
                  .type = ParamType::Int,
                  .default_value = 0,
                  .doc = "if > 0: strength is meant for a map this many texels wide, and a map W texels wide "
                         "uses strength * W / reference_width, so features sized in UV units tilt the "
                         "normals equally at any resolution",
                  .min = 0.0,
                  .max = 1048576.0},
                 {.name = "method",
                  .type = ParamType::Enum,
                  .default_value = "sobel",
                  .doc = "slope estimate: sobel (3x3, smoother) or central differences",
                  .choices = choice_names(kNormalMethods)},
                 {.name = "convention",
                  .type = ParamType::Enum,
                  .default_value = "opengl",
                  .doc = "green channel: opengl (+Y up) or directx (+Y down)",
                  .choices = choice_names(kNormalConventions)},
                 {.name = "edge",
                  .type = ParamType::Enum,
                  .default_value = "clamp",
                  .doc = "beyond the border: clamp, zero, mirror, wrap (tiling textures)",
                  .choices = choice_names(kEdges)}},
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const NormalMethod m = p.get_enum("method", kNormalMethods);
  const NormalConvention c = p.get_enum("convention", kNormalConventions);
  const Edge e = p.get_enum("edge", kEdges);
  auto out = std::make_shared<Image>();
  out->role = ImageRole::Data;
  const int64_t ref = p.get_int("reference_width");
  for (const ImageTile& t : in->tiles) {
    ctx.check_image_size("image", t.buffer.width, t.buffer.height, 3);
    const double strength = p.get_float("strength") * (ref > 0 ? double(t.buffer.width) / double(ref) : 1.0);
    out->tiles.push_back(
        {t.udim, blame("image", [&] { return normal_from_height(t.buffer, float(strength), m, c, e); })});
    ctx.check_cancelled();
  }
  ctx.set_output("image", out);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
