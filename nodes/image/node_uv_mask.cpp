// uv.mask: the UV layout's islands as an image.
#include <cmath>
#include <memory>
#include <set>

#include "image/island_map.h"
#include "image/node_common.h"
#include "texgraph/domain/contacts.h"
#include "texgraph/domain/uv_layout.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

// A 0/1 mask of the islands, or each texel's island id (true).
constexpr Choice<bool> kIdOutput[] = {{"mask", false}, {"id", true}};

NodeSpec spec() {
  return {
      .type = "uv.mask",
      .version = 1,
      .doc =
          "Rasterizes the UV layout's triangles (conservatively: a texel is in if a triangle overlaps it "
          "with positive area) into a 1-channel data image per UDIM tile the layout touches (always 1001): "
          "output = mask gives 1 inside an island and 0 outside; output = id gives island id + 1 (0 "
          "outside).",
      .inputs = {{.name = "layout", .type = "uvlayout", .doc = "the scratchee's UV layout"}},
      .outputs = {{.name = "image", .type = "image", .doc = "mask or island ids (data)"}},
      .params = {{.name = "resolution",
                  .type = ParamType::IntPair,
                  .default_value = ParamValue::array({1024, 1024}),
                  .doc = "[width, height] of each tile",
                  .min = 1.0,
                  .max = 65536.0},
                 {.name = "output",
                  .type = ParamType::Enum,
                  .default_value = "mask",
                  .doc = "mask (0/1) or id (island id + 1, 0 outside)",
                  .choices = choice_names(kIdOutput)}},
  };
}

void compute(ComputeContext& ctx) {
  auto layout = ctx.input_as<UvLayout>("layout");
  if (!layout) throw NodeError("layout", "expects a uvlayout");
  const auto [W, H] = resolution_param(ctx, "resolution", 1);
  const bool ids = ctx.params().get_enum("output", kIdOutput);
  std::set<int> udims = {1001};
  for (const glm::uvec3& t : layout->triangles) {
    if (t.x >= layout->uv.size() || t.y >= layout->uv.size() || t.z >= layout->uv.size()) continue;
    const glm::vec2 c = (layout->uv[t.x] + layout->uv[t.y] + layout->uv[t.z]) / 3.f;
    if (c.x >= 0 && c.x < 10 && c.y >= 0 && c.y < 100) udims.insert(udim_of(c));
  }
  auto out = std::make_shared<Image>();
  out->role = ImageRole::Data;
  for (int u : udims) {
    const IslandMap m = blame("layout", [&] { return rasterize_islands(*layout, W, H, u); });
    ImageBuffer b(W, H, 1);
    for (size_t i = 0; i < b.pixels.size(); ++i)
      b.pixels[i] = m.id[i] < 0 ? 0.f : ids ? float(m.id[i]) + 1.f : 1.f;
    out->tiles.push_back({u, std::move(b)});
    ctx.check_cancelled();
  }
  ctx.set_output("image", out);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
