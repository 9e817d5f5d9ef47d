#pragma once
// What filter.box and filter.gaussian share: the 'layout' input and the 'island_aware' param, and
// their compute's frame (the image smoothed tile by tile, each tile within its UV islands if asked).
#include <memory>
#include <string>

#include "image/island_map.h"
#include "image/node_common.h"
#include "texgraph/domain/uv_layout.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {

inline PortSpec layout_input_spec(const std::string& doc) {
  return {.name = "layout", .type = "uvlayout", .doc = doc, .required = false};
}

inline ParamSpec island_aware_spec(const std::string& doc) {
  return {.name = "island_aware", .type = ParamType::Bool, .default_value = false, .doc = doc};
}

// The 'image' input smoothed tile by tile: filter(tile, islands) gives the smoothed buffer, with
// `islands` the tile's island map rasterized from 'layout' when island_aware is on, else null.
// Output 'image', with the input's role and tiles.
template <class Filter>
void compute_filter(ComputeContext& ctx, Filter&& filter) {
  auto in = image_input(ctx, "image");
  const bool islands = ctx.params().get_bool("island_aware");
  auto layout = ctx.input_as<UvLayout>("layout");
  if (islands && !layout) throw NodeError("island_aware", "island_aware needs the 'layout' input connected");
  ctx.set_output("image", map_tiles(ctx, *in, in->role, [&](const ImageTile& t) {
                   if (!islands) return filter(t, static_cast<const IslandMap*>(nullptr));
                   const IslandMap m = blame("layout", [&] {
                     return rasterize_islands(*layout, t.buffer.width, t.buffer.height, t.udim);
                   });
                   ctx.check_cancelled();
                   return filter(t, &m);
                 }));
}

}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
