#pragma once
// Shared plumbing of the separable filters: the output regions (whole image, or one island's bounding
// box), the column map of a region's "virtual" columns (the region widened by the filter radius, each
// mapped to a source column through the edge mode) and the fixed task layout.
#include <cstdint>
#include <vector>

#include "image/edge.h"
#include "image/island_map.h"
#include "image/parallel.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::detail {

struct Region {
  int32_t island;  // -1: plain filter over the whole image
  int x0, y0, x1, y1;
};

// Virtual columns j = 0 .. width + 2r - 1 stand at image column x0 - r + j.
struct ColumnMap {
  std::vector<int> src;            // source column, -1 for zero padding
  int run_begin = 0, run_end = 0;  // virtual columns [run_begin, run_end) map to consecutive source columns
  int run_src = 0;                 // source column of run_begin
  ColumnMap(int x0, int x1, int r, int W, Edge e) {
    const int vw = x1 - x0 + 2 * r;
    src.resize(size_t(vw));
    for (int j = 0; j < vw; ++j) src[size_t(j)] = edge_index(x0 - r + j, W, e);
    // Longest stretch where the virtual column is inside the image (identity map).
    run_begin = std::max(0, r - x0);
    run_end = std::min(vw, W - x0 + r);
    if (run_end < run_begin) run_end = run_begin;
    run_src = x0 - r + run_begin;
  }
  int width() const { return int(src.size()); }
};

inline std::vector<Region> regions_for(const ImageBuffer& src, const IslandMap* islands, int threads) {
  std::vector<Region> regions;
  if (!islands) {
    regions.push_back({-1, 0, 0, src.width, src.height});
  } else {
    for (const IslandBox& b : island_boxes(*islands, threads))
      regions.push_back({b.island, b.x0, b.y0, b.x1, b.y1});
  }
  return regions;
}

// Runs f(region, ya, yb) over every region cut into row chunks of `chunk_rows`, in parallel.
template <class F>
void for_region_chunks(const std::vector<Region>& regions, int chunk_rows, int threads, F&& f) {
  struct Task {
    size_t region;
    int ya, yb;
  };
  std::vector<Task> tasks;
  for (size_t i = 0; i < regions.size(); ++i)
    for (int y = regions[i].y0; y < regions[i].y1; y += chunk_rows)
      tasks.push_back({i, y, std::min(regions[i].y1, y + chunk_rows)});
  parallel_ranges(0, int64_t(tasks.size()), threads, 1, [&](int64_t a, int64_t b) {
    for (int64_t t = a; t < b; ++t)
      f(regions[tasks[size_t(t)].region], tasks[size_t(t)].ya, tasks[size_t(t)].yb);
  });
}

}  // namespace imaging::detail
TEXGRAPH_END_NAMESPACE  // namespace texgraph
