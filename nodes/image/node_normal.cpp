// normal.from_height: tangent-space normal map from a height map.
#include <memory>

#include "image/node_common.h"
#include "image/normal_map.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "normal.from_height";
  s.version = 2;
  s.doc =
      "Tangent-space normal map of channel 0 of a height map: n = normalize(-strength dh/dx, -strength "
      "dh/dy, 1) "
      "with slopes per texel, x to the right and y up the image (+V). A height ramp of 1/strength per texel "
      "tilts the normal 45 degrees. convention = opengl has +Y up (green = up, glTF/Blender), directx flips "
      "green. Output RGB data image n * 0.5 + 0.5.";
  s.inputs = {{"image", "image", "height map (channel 0 is used)"}};
  s.outputs = {{"image", "image", "normal map, 3 channels (data)"}};
  s.params = {
      {"strength", ParamType::Float, 2.0, "slope multiplier", 0.0, 1000.0},
      {"reference_width", ParamType::Int, 0,
       "if > 0: strength is meant for a map this many texels wide, and a map W texels wide uses strength * W "
       "/ "
       "reference_width, so features sized in UV units tilt the normals equally at any resolution",
       0.0, 1048576.0},
      {"method",
       ParamType::Enum,
       "sobel",
       "slope estimate: sobel (3x3, smoother) or central differences",
       {},
       {},
       {"sobel", "central"}},
      {"convention",
       ParamType::Enum,
       "opengl",
       "green channel: opengl (+Y up) or directx (+Y down)",
       {},
       {},
       {"opengl", "directx"}},
      {"edge",
       ParamType::Enum,
       "clamp",
       "beyond the border: clamp, zero, mirror, wrap (tiling textures)",
       {},
       {},
       edge_choices()},
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const NormalMethod m = p.get_string("method") == "central" ? NormalMethod::Central : NormalMethod::Sobel;
  const NormalConvention c =
      p.get_string("convention") == "directx" ? NormalConvention::DirectX : NormalConvention::OpenGL;
  const Edge e = edge_param(p);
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
