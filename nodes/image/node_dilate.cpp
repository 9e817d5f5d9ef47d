// dilate: edge padding beyond the UV islands so mipmapped renders show no seams.
#include <memory>

#include "image/dilate.h"
#include "image/island_map.h"
#include "image/node_common.h"
#include "texgraph/domain/uv_layout.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "dilate",
      .version = 1,
      .doc =
          "Fills texels outside the UV islands from the islands (edge padding), so mipmaps and bilinear "
          "lookups near island borders do not pull in the background. Islands come from 'layout' "
          "(conservatively rasterized) or, without it, from the image's alpha (> 0). pixels = N: texels "
          "within N texels (Euclidean) copy their nearest island texel (exact, O(texels)); pixels = 0: "
          "everything outside is filled by OpenImageIO's push-pull hole filling. Island texels are never "
          "changed.",
      .inputs = {{.name = "image", .type = "image", .doc = "image to pad"},
                 {.name = "layout",
                  .type = "uvlayout",
                  .doc = "the UV layout whose islands are kept (else the image's alpha)",
                  .required = false}},
      .outputs = {{.name = "image", .type = "image", .doc = "padded image, same role and tiles"}},
      .params = {{.name = "pixels",
                  .type = ParamType::Int,
                  .default_value = 16,
                  .doc = "padding width in texels; 0 = fill everything (push-pull)",
                  .min = 0.0,
                  .max = 65536.0}},
  };
}

void compute(ComputeContext& ctx) {
  auto in = image_input(ctx, "image");
  auto layout = ctx.input_as<UvLayout>("layout");
  const int pixels = int(ctx.params().get_int("pixels"));
  auto out = std::make_shared<Image>();
  out->role = in->role;
  for (const ImageTile& t : in->tiles) {
    const ImageBuffer& b = t.buffer;
    std::vector<uint8_t> inside(size_t(b.width) * size_t(b.height));
    if (layout) {
      const IslandMap m =
          blame("layout", [&] { return rasterize_islands(*layout, b.width, b.height, t.udim); });
      for (size_t i = 0; i < inside.size(); ++i) inside[i] = m.id[i] >= 0;
    } else {
      if (b.channels != 2 && b.channels != 4)
        throw NodeError("layout", "connect a 'layout', or give the image an alpha channel (it has " +
                                      std::to_string(b.channels) + " channels)");
      for (size_t i = 0; i < inside.size(); ++i)
        inside[i] = b.pixels[i * size_t(b.channels) + size_t(b.channels - 1)] > 0.f;
    }
    ctx.check_cancelled();
    out->tiles.push_back({t.udim, blame("pixels", [&] { return dilate(b, inside, pixels); })});
    ctx.check_cancelled();
  }
  ctx.set_output("image", out);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
