#pragma once
// What filter.box and filter.gaussian share: the optional restriction of each texel's window to its UV
// island (param 'island_aware', input 'layout').
#include <memory>

#include "image/island_map.h"
#include "image/node_common.h"
#include "texgraph/contacts.h"

namespace texgraph::imaging::nodes {

// The layout the windows are restricted to: null when 'island_aware' is false; NodeError("island_aware")
// when it is true and 'layout' is not connected.
inline std::shared_ptr<const UvLayout> island_layout(const ComputeContext& ctx) {
  if (!ctx.params().get_bool("island_aware")) return nullptr;
  auto layout = ctx.input_as<UvLayout>("layout");
  if (!layout) throw NodeError("island_aware", "island_aware needs the 'layout' input connected");
  return layout;
}

// The islands of `layout` rasterized at the size of tile `t` (a bad layout is blamed on 'layout').
inline IslandMap tile_islands(const UvLayout& layout, const ImageTile& t) {
  return blame("layout", [&] { return rasterize_islands(layout, t.buffer.width, t.buffer.height, t.udim); });
}

}  // namespace texgraph::imaging::nodes
