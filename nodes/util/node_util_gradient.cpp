// util.gradient: an image whose texels hold their own UVs. For embedding and binding tests (pixel
// layout checks against a formula) without the image-processing families.
#include <memory>

#include "gradient.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE

ImageBuffer uv_gradient(int width, int height, int channels) {
  ImageBuffer b(width, height, channels);
  const double texels = double(width) * double(height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float values[4] = {float((x + 0.5) / width), float(1.0 - (y + 0.5) / height),
                               float((double(y) * width + x) / texels), 1.f};
      for (int c = 0; c < channels; ++c) b.at(x, y, c) = values[c];
    }
  return b;
}

namespace {
constexpr Choice<ImageRole> kRoles[] = {{"data", ImageRole::Data}, {"color", ImageRole::Color}};

NodeSpec spec() {
  return {
      .type = "util.gradient",
      .doc =
          "An image whose texels hold their own texture coordinates: u, v (V up), a texel index ramp and 1. "
          "Utility node for tests of pixel layout and of embedding.",
      .outputs = {{.name = "image", .type = "image", .doc = "the gradient"}},
      .params = {{.name = "resolution",
                  .type = ParamType::IntPair,
                  .default_value = ParamValue::array({8, 8}),
                  .doc = "[width, height]",
                  .min = 1.0,
                  .max = 65536.0},
                 {.name = "channels",
                  .type = ParamType::Int,
                  .default_value = 3,
                  .doc = "channels: u, v, index ramp, 1",
                  .min = 1.0,
                  .max = 4.0},
                 {.name = "role",
                  .type = ParamType::Enum,
                  .default_value = "data",
                  .doc = "data or color (linear light)",
                  .choices = choice_names(kRoles)}},
  };
}
void compute(ComputeContext& ctx) {
  auto [w, h] = ctx.params().get_int_pair("resolution");
  const int64_t c = ctx.params().get_int("channels");
  ctx.check_image_size("resolution", w, h, c);
  const ImageRole role = ctx.params().get_enum("role", kRoles);
  ctx.set_output("image", std::make_shared<Image>(uv_gradient(int(w), int(h), int(c)), role));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
