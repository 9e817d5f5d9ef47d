#pragma once
// Shared plumbing of the separable filters: the output regions (whole image, or one island's bounding
// box), the column map of a region's "virtual" columns (the region widened by the filter radius, each
// mapped to a source column through the edge mode), the fixed task layout and the channel dispatch.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "image/edge.h"
#include "image/island_map.h"
#include "image/parallel.h"
#include "texgraph/export.h"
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
  // column(j, x) for every virtual column before the stretch that maps to a source column x, then
  // stretch() for [run_begin, run_end), then column(j, x) for those after it.
  template <class Column, class Stretch>
  void visit(Column&& column, Stretch&& stretch) const {
    for (int j = 0; j < run_begin; ++j)
      if (src[size_t(j)] >= 0) column(j, src[size_t(j)]);
    stretch();
    for (int j = run_end; j < width(); ++j)
      if (src[size_t(j)] >= 0) column(j, src[size_t(j)]);
  }
};

// An island-aware filter's island map must cover the image texel for texel.
inline void check_island_map_size(const ImageBuffer& src, const IslandMap& islands) {
  if (islands.width != src.width || islands.height != src.height)
    throw std::invalid_argument("island map is " + std::to_string(islands.width) + "x" +
                                std::to_string(islands.height) + ", image is " + std::to_string(src.width) +
                                "x" + std::to_string(src.height));
}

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

// Calls f(std::integral_constant<int, C>{}) with C = channels for 1 to 4 channels (inner loops then know
// the count at compile time), C = 0 for any other count.
template <class F>
void with_channel_count(int channels, F&& f) {
  switch (channels) {
    case 1:
      return f(std::integral_constant<int, 1>{});
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 4:
      return f(std::integral_constant<int, 4>{});
    default:
      return f(std::integral_constant<int, 0>{});
  }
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

// A filter's pass over the image: chunk(region, ya, yb, channels) for every row chunk of every region
// (the whole image, or each island's box when `islands` is given), `channels` a
// std::integral_constant as with_channel_count gives it.
template <class Chunk>
void filter_chunks(const ImageBuffer& src, const IslandMap* islands, int chunk_rows, int threads,
                   Chunk&& chunk) {
  const std::vector<Region> regions = regions_for(src, islands, threads);
  for_region_chunks(regions, chunk_rows, threads, [&](const Region& g, int ya, int yb) {
    with_channel_count(src.channels, [&](auto channels) { chunk(g, ya, yb, channels); });
  });
}

}  // namespace imaging::detail
TEXGRAPH_END_NAMESPACE  // namespace texgraph
