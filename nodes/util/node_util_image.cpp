// util.image: a constant float image. For tests and benchmarks of image-valued edges and the cache
// before the real image nodes exist.
#include <memory>

#include "texgraph/image.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  return {
      .type = "util.image",
      .doc =
          "A float image of `width` x `height` x `channels` with every sample equal to `value`. Utility node "
          "for tests and benchmarks.",
      .outputs = {{.name = "image", .type = "image", .doc = "the constant image (data role)"}},
      .params = {{.name = "width",
                  .type = ParamType::Int,
                  .default_value = 64,
                  .doc = "pixels across",
                  .min = 1.0,
                  .max = 65536.0},
                 {.name = "height",
                  .type = ParamType::Int,
                  .default_value = 64,
                  .doc = "pixels down",
                  .min = 1.0,
                  .max = 65536.0},
                 {.name = "channels",
                  .type = ParamType::Int,
                  .default_value = 1,
                  .doc = "channels per pixel",
                  .min = 1.0,
                  .max = 4.0},
                 {.name = "value", .type = ParamType::Float, .default_value = 0.0, .doc = "every sample"}},
  };
}
void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  int64_t w = p.get_int("width"), h = p.get_int("height"), c = p.get_int("channels");
  ctx.check_image_size("width", w, h, c);
  ImageBuffer buffer(int(w), int(h), int(c), float(p.get_float("value")));
  ctx.set_output("image", std::make_shared<Image>(std::move(buffer), ImageRole::Data));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
