#pragma once
// UV islands rasterized to a texel grid: which island (if any) each texel belongs to.
//
// Rasterization is conservative: a texel belongs to a triangle's island if the triangle overlaps the
// texel's square with positive area (touching an edge or corner is not enough), so a UV quad aligned to
// texel boundaries covers exactly its texels and a thin sliver still claims the texels it crosses.
// A texel claimed by several islands goes to an island whose triangle covers the texel centre, then to
// the smallest island id: the result does not depend on triangle order or thread count.
#include <cstdint>
#include <vector>

#include "texgraph/domain/uv_layout.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

struct IslandMap {
  int width = 0, height = 0;
  std::vector<int32_t> id;  // per texel, row 0 at the top; -1 = outside every island
  int32_t at(int x, int y) const { return id[size_t(y) * size_t(width) + size_t(x)]; }
};

// Rasterizes the triangles of `layout` that fall in UDIM tile `udim` (u, v shifted by the tile offset).
// Island ids are layout.island[t] (or the triangle index if layout.island is empty).
// Throws std::invalid_argument on out-of-range indices.
IslandMap rasterize_islands(const UvLayout& layout, int width, int height, int udim = 1001, int threads = 0);

// Bounding box of each island's texels: x0 <= x < x1, y0 <= y < y1.
struct IslandBox {
  int32_t island;
  int x0, y0, x1, y1;
};
// Islands present in the map, by ascending id.
std::vector<IslandBox> island_boxes(const IslandMap& map, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
