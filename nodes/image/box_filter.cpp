#include "image/box_filter.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "image/buffer.h"
#include "image/filter_regions.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

using detail::ColumnMap;
using detail::Region;

// The chunk layout depends only on the radius: running sums restart at each chunk, so it must not depend
// on the thread count. A chunk pays 2r+1 rows to prime its column sums; 4x that keeps the cost flat.
int chunk_rows_for(int r) { return std::max(64, 4 * (2 * r + 1)); }

// One chunk [ya, yb) of one region. CT: channel count known at compile time (0 = use src.channels).
template <bool Masked, int CT>
void box_chunk(const ImageBuffer& src, const int32_t* ids, const Region& g, int ya, int yb, int r, Edge edge,
               ImageBuffer& dst) {
  const int W = src.width, H = src.height;
  const int C = CT > 0 ? CT : src.channels;
  const ColumnMap cm(g.x0, g.x1, r, W, edge);
  const int VW = cm.width(), RW = g.x1 - g.x0;
  std::vector<double> sum(size_t(VW) * size_t(C), 0.0);
  std::vector<int32_t> nz(size_t(VW) * size_t(C), 0);
  std::vector<int32_t> den(Masked ? size_t(VW) : 0, 0);
  const double n = double(2 * r + 1) * double(2 * r + 1);

  // Adds (sign +1) or removes (sign -1) source row yv (before edge mapping) from the column sums.
  auto update = [&](int yv, int sign) {
    const int yy = edge_index(yv, H, edge);
    if (yy < 0) return;
    const float* row = src.pixels.data() + size_t(yy) * size_t(W) * size_t(C);
    const int32_t* idrow = Masked ? ids + size_t(yy) * size_t(W) : nullptr;
    const double s = sign;
    auto column = [&](int j, int x) {
      if constexpr (Masked) {
        if (idrow[x] != g.island) return;
        den[size_t(j)] += sign;
      }
      for (int c = 0; c < C; ++c) {
        const float v = row[size_t(x) * size_t(C) + size_t(c)];
        const size_t k = size_t(j) * size_t(C) + size_t(c);
        sum[k] += s * double(v);
        nz[k] += sign * int32_t(v != 0.f);
        if (nz[k] == 0) sum[k] = 0.0;
      }
    };
    cm.visit(column, [&] {
      if constexpr (!Masked) {
        // The contiguous stretch as one flat, vectorizable loop.
        const size_t len = size_t(cm.run_end - cm.run_begin) * size_t(C);
        const float* p = row + size_t(cm.run_src) * size_t(C);
        double* sp = sum.data() + size_t(cm.run_begin) * size_t(C);
        int32_t* zp = nz.data() + size_t(cm.run_begin) * size_t(C);
        for (size_t k = 0; k < len; ++k) {
          const float v = p[k];
          const int32_t z = zp[k] + sign * int32_t(v != 0.f);
          zp[k] = z;
          sp[k] = z == 0 ? 0.0 : sp[k] + s * double(v);
        }
      } else {
        for (int j = cm.run_begin; j < cm.run_end; ++j) column(j, cm.run_src + (j - cm.run_begin));
      }
    });
  };

  for (int y = ya - r; y <= ya + r; ++y) update(y, +1);
  std::vector<double> acc(static_cast<size_t>(C));
  std::vector<int32_t> anz(static_cast<size_t>(C));
  for (int y = ya; y < yb; ++y) {
    // Horizontal running sums over virtual columns [k, k + 2r] for region column k.
    float* out = dst.pixels.data() + (size_t(y) * size_t(W) + size_t(g.x0)) * size_t(C);
    const int32_t* idout = Masked ? ids + size_t(y) * size_t(W) + size_t(g.x0) : nullptr;
    int32_t aden = 0;
    for (int c = 0; c < C; ++c) {
      acc[size_t(c)] = 0.0;
      anz[size_t(c)] = 0;
    }
    for (int j = 0; j <= 2 * r; ++j) {
      for (int c = 0; c < C; ++c) {
        acc[size_t(c)] += sum[size_t(j) * size_t(C) + size_t(c)];
        anz[size_t(c)] += nz[size_t(j) * size_t(C) + size_t(c)];
      }
      if constexpr (Masked) aden += den[size_t(j)];
    }
    for (int k = 0; k < RW; ++k) {
      if (k > 0) {
        const size_t in = size_t(k + 2 * r) * size_t(C), outk = size_t(k - 1) * size_t(C);
        for (int c = 0; c < C; ++c) {
          anz[size_t(c)] += nz[in + size_t(c)] - nz[outk + size_t(c)];
          acc[size_t(c)] =
              anz[size_t(c)] == 0 ? 0.0 : acc[size_t(c)] + (sum[in + size_t(c)] - sum[outk + size_t(c)]);
        }
        if constexpr (Masked) aden += den[size_t(k + 2 * r)] - den[size_t(k - 1)];
      }
      if constexpr (Masked) {
        if (idout[k] != g.island) continue;
        for (int c = 0; c < C; ++c)
          out[size_t(k) * size_t(C) + size_t(c)] = float(acc[size_t(c)] / double(aden));
      } else {
        for (int c = 0; c < C; ++c) out[size_t(k) * size_t(C) + size_t(c)] = float(acc[size_t(c)] / n);
      }
    }
    if (y + 1 < yb) {
      update(y + r + 1, +1);
      update(y - r, -1);
    }
  }
}

template <bool Masked>
void run(const ImageBuffer& src, const IslandMap* islands, int r, Edge edge, ImageBuffer& dst, int threads) {
  const int32_t* ids = islands ? islands->id.data() : nullptr;
  detail::filter_chunks(src, islands, chunk_rows_for(r), threads,
                        [&](const Region& g, int ya, int yb, auto ct) {
                          box_chunk<Masked, decltype(ct)::value>(src, ids, g, ya, yb, r, edge, dst);
                        });
}

void check(const ImageBuffer& src, int radius) {
  if (radius < 0) throw std::invalid_argument("radius must be >= 0");
  if (src.pixels.size() != size_t(src.width) * size_t(src.height) * size_t(src.channels))
    throw std::invalid_argument("image buffer size does not match its shape");
}

}  // namespace

ImageBuffer box_filter(const ImageBuffer& src, int radius, Edge edge, int threads) {
  check(src, radius);
  if (radius == 0 || src.pixels.empty()) return src;
  ImageBuffer dst = make_buffer(src.width, src.height, src.channels);
  run<false>(src, nullptr, radius, edge, dst, threads);
  return dst;
}

ImageBuffer box_filter(const ImageBuffer& src, const IslandMap& islands, int radius, Edge edge, int threads) {
  check(src, radius);
  detail::check_island_map_size(src, islands);
  ImageBuffer dst = copy_buffer(src);
  if (radius == 0 || src.pixels.empty()) return dst;
  run<true>(src, &islands, radius, edge, dst, threads);
  return dst;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
