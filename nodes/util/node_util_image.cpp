// util.image: a constant float image. For tests and benchmarks of image-valued edges and the cache
// before the real image nodes exist.
#include <memory>

#include "texgraph/image.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  NodeSpec s;
  s.type = "util.image";
  s.doc =
      "A float image of `width` x `height` x `channels` with every sample equal to `value`. Utility node "
      "for tests and benchmarks.";
  s.outputs = {{"image", "image", "the constant image (data role)"}};
  s.params = {{"width", ParamType::Int, 64, "pixels across", 1.0, 65536.0},
              {"height", ParamType::Int, 64, "pixels down", 1.0, 65536.0},
              {"channels", ParamType::Int, 1, "channels per pixel", 1.0, 4.0},
              {"value", ParamType::Float, 0.0, "every sample"}};
  return s;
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
