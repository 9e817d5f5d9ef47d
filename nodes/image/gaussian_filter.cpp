#include "image/gaussian_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "image/buffer.h"
#include "image/filter_regions.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

using detail::ColumnMap;
using detail::Region;

// Rows are computed independently (no running state), so any chunk layout gives the same bytes.
constexpr int kChunkRows = 32;

template <bool Masked, int CT>
void gauss_chunk(const ImageBuffer& src, const int32_t* ids, const Region& g, int ya, int yb,
                 const std::vector<float>& k, Edge edge, ImageBuffer& dst) {
  const int W = src.width, H = src.height;
  const int C = CT > 0 ? CT : src.channels;
  const int R = int(k.size() / 2);
  const ColumnMap cm(g.x0, g.x1, R, W, edge);
  const int VW = cm.width(), RW = g.x1 - g.x0;
  std::vector<float> col(size_t(VW) * size_t(C));
  std::vector<float> cden(Masked ? size_t(VW) : 0);
  for (int y = ya; y < yb; ++y) {
    std::fill(col.begin(), col.end(), 0.f);
    if constexpr (Masked) std::fill(cden.begin(), cden.end(), 0.f);
    // Vertical pass into the virtual columns.
    for (int dy = -R; dy <= R; ++dy) {
      const int yy = edge_index(y + dy, H, edge);
      if (yy < 0) continue;
      const float w = k[size_t(dy + R)];
      const float* row = src.pixels.data() + size_t(yy) * size_t(W) * size_t(C);
      const int32_t* idrow = Masked ? ids + size_t(yy) * size_t(W) : nullptr;
      auto column = [&](int j, int x) {
        float m = w;
        if constexpr (Masked) {
          if (idrow[x] != g.island) return;
          cden[size_t(j)] += w;
        }
        for (int c = 0; c < C; ++c)
          col[size_t(j) * size_t(C) + size_t(c)] += m * row[size_t(x) * size_t(C) + size_t(c)];
      };
      cm.visit(column, [&] {
        if constexpr (!Masked) {
          const size_t len = size_t(cm.run_end - cm.run_begin) * size_t(C);
          const float* p = row + size_t(cm.run_src) * size_t(C);
          float* q = col.data() + size_t(cm.run_begin) * size_t(C);
          for (size_t i = 0; i < len; ++i) q[i] += w * p[i];
        } else {
          for (int j = cm.run_begin; j < cm.run_end; ++j) column(j, cm.run_src + (j - cm.run_begin));
        }
      });
    }
    // Horizontal pass.
    float* out = dst.pixels.data() + (size_t(y) * size_t(W) + size_t(g.x0)) * size_t(C);
    const int32_t* idout = Masked ? ids + size_t(y) * size_t(W) + size_t(g.x0) : nullptr;
    for (int x = 0; x < RW; ++x) {
      if constexpr (Masked) {
        if (idout[x] != g.island) continue;
      }
      float acc[CT > 0 ? CT : 64];
      const int cc = std::min(C, 64);
      for (int c = 0; c < cc; ++c) acc[c] = 0.f;
      float den = 0.f;
      for (int t = 0; t <= 2 * R; ++t) {
        const float w = k[size_t(t)];
        const float* v = col.data() + size_t(x + t) * size_t(C);
        for (int c = 0; c < cc; ++c) acc[c] += w * v[c];
        if constexpr (Masked) den += w * cden[size_t(x + t)];
      }
      for (int c = 0; c < cc; ++c) out[size_t(x) * size_t(C) + size_t(c)] = Masked ? acc[c] / den : acc[c];
    }
  }
}

template <bool Masked>
void run(const ImageBuffer& src, const IslandMap* islands, const std::vector<float>& k, Edge edge,
         ImageBuffer& dst, int threads) {
  const int32_t* ids = islands ? islands->id.data() : nullptr;
  detail::filter_chunks(src, islands, kChunkRows, threads, [&](const Region& g, int ya, int yb, auto ct) {
    gauss_chunk<Masked, decltype(ct)::value>(src, ids, g, ya, yb, k, edge, dst);
  });
}

void check(const ImageBuffer& src) {
  if (src.channels > 64) throw std::invalid_argument("gaussian filter supports at most 64 channels");
}

}  // namespace

std::vector<float> gaussian_kernel(double sigma) {
  if (!(sigma > 0.0)) return {1.f};
  const int R = std::max(1, int(std::ceil(3.0 * sigma)));
  std::vector<double> w(size_t(2 * R + 1));
  double total = 0;
  for (int i = -R; i <= R; ++i) total += w[size_t(i + R)] = std::exp(-double(i) * i / (2.0 * sigma * sigma));
  std::vector<float> k(w.size());
  for (size_t i = 0; i < w.size(); ++i) k[i] = float(w[i] / total);
  return k;
}

ImageBuffer gaussian_filter(const ImageBuffer& src, double sigma, Edge edge, int threads) {
  check(src);
  const std::vector<float> k = gaussian_kernel(sigma);
  if (k.size() == 1 || src.pixels.empty()) return src;
  ImageBuffer dst = make_buffer(src.width, src.height, src.channels);
  run<false>(src, nullptr, k, edge, dst, threads);
  return dst;
}

ImageBuffer gaussian_filter(const ImageBuffer& src, const IslandMap& islands, double sigma, Edge edge,
                            int threads) {
  check(src);
  detail::check_island_map_size(src, islands);
  const std::vector<float> k = gaussian_kernel(sigma);
  ImageBuffer dst = copy_buffer(src);
  if (k.size() == 1 || src.pixels.empty()) return dst;
  run<true>(src, &islands, k, edge, dst, threads);
  return dst;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
