#include "image/dilate.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "image/buffer.h"
#include "image/oiio_module.h"
#include "image/parallel.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

constexpr int kNone = -1;

// Felzenszwalb & Huttenlocher's 1-D squared distance transform on a row with sample costs f (INF = none),
// returning per x the argmin x' of (x - x')^2 + f(x'). Ties go to the smaller x'.
void row_transform(const int64_t* f, int n, int64_t* arg, std::vector<int>& v, std::vector<double>& z) {
  const int64_t inf = std::numeric_limits<int64_t>::max();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == inf) continue;
    while (k >= 0) {
      const int p = v[size_t(k)];
      const double s = (double(f[q] + int64_t(q) * q) - double(f[p] + int64_t(p) * p)) / (2.0 * (q - p));
      if (s <= z[size_t(k)])
        --k;
      else {
        ++k;
        v[size_t(k)] = q;
        z[size_t(k)] = s;
        break;
      }
    }
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
    }
  }
  if (k < 0) {
    std::fill(arg, arg + n, int64_t(kNone));
    return;
  }
  int j = 0;
  for (int x = 0; x < n; ++x) {
    while (j < k && z[size_t(j) + 1] < double(x)) ++j;
    // At an exact boundary both parabolas are equal: keep the left one (smaller x').
    arg[x] = v[size_t(j)];
  }
}

// Calls row_fn(y, xs, rows) for every image row: for each x, the nearest inside texel is
// (xs[x], rows[xs[x]]) (xs[x] = -1: none). Pass 1 finds per column the nearest inside row, pass 2 the
// lower envelope of parabolas along each row (Felzenszwalb & Huttenlocher), so the cost is O(W H)
// whatever the distance.
// Pass 1 of the distance transform: per texel, the nearest inside row of its column (ties: above), as T
// (int16_t is enough below 32768 rows and halves the memory of this per-texel map).
template <class T>
void column_pass(const std::vector<uint8_t>& inside, int W, int H, int threads, std::vector<T>& near_row) {
  const T none = T(kNone);
  assign_large(near_row, size_t(W) * size_t(H), none);
  const int block = 256;
  parallel_ranges(0, (W + block - 1) / block, threads, 1, [&](int64_t b0, int64_t b1) {
    for (int64_t b = b0; b < b1; ++b) {
      const int x0 = int(b) * block, x1 = std::min(W, x0 + block);
      std::vector<T> last(static_cast<size_t>(x1 - x0), none);
      for (int y = 0; y < H; ++y)
        for (int x = x0; x < x1; ++x) {
          const size_t i = size_t(y) * size_t(W) + size_t(x);
          if (inside[i]) last[size_t(x - x0)] = T(y);
          near_row[i] = last[size_t(x - x0)];
        }
      std::fill(last.begin(), last.end(), none);
      for (int y = H - 1; y >= 0; --y)
        for (int x = x0; x < x1; ++x) {
          const size_t i = size_t(y) * size_t(W) + size_t(x);
          if (inside[i]) last[size_t(x - x0)] = T(y);
          const T below = last[size_t(x - x0)];
          if (below == none) continue;
          const T above = near_row[i];
          if (above == none || (below - y) < (y - above)) near_row[i] = below;
        }
    }
  });
}

// Calls row_fn(y, xs, rows) for every image row: for each x, the nearest inside texel is
// (xs[x], rows[xs[x]]) (xs[x] = -1: none). Pass 1 finds per column the nearest inside row, pass 2 the
// lower envelope of parabolas along each row (Felzenszwalb & Huttenlocher), so the cost is O(W H)
// whatever the distance.
template <class T, class RowFn>
void nearest_rows_as(const std::vector<uint8_t>& inside, int W, int H, int threads, RowFn&& row_fn) {
  std::vector<T> near_row;
  column_pass(inside, W, H, threads, near_row);
  const T none = T(kNone);
  parallel_rows(
      0, H, threads,
      [&](int y0, int y1) {
        std::vector<int64_t> f(static_cast<size_t>(W)), arg(static_cast<size_t>(W));
        std::vector<int> v(static_cast<size_t>(W));
        std::vector<double> z(static_cast<size_t>(W) + 1);
        for (int y = y0; y < y1; ++y) {
          const T* nr = near_row.data() + size_t(y) * size_t(W);
          for (int x = 0; x < W; ++x) {
            const int64_t d = int64_t(nr[x]) - y;
            f[size_t(x)] = nr[x] == none ? std::numeric_limits<int64_t>::max() : d * d;
          }
          row_transform(f.data(), W, arg.data(), v, z);
          row_fn(y, arg.data(), nr);
        }
      },
      16);
}

template <class RowFn>
void nearest_rows(const std::vector<uint8_t>& inside, int W, int H, int threads, RowFn&& row_fn) {
  if (H < 32767)
    nearest_rows_as<int16_t>(inside, W, H, threads, row_fn);
  else
    nearest_rows_as<int32_t>(inside, W, H, threads, row_fn);
}

}  // namespace

NearestMap nearest_inside(const std::vector<uint8_t>& inside, int W, int H, int threads) {
  if (inside.size() != size_t(W) * size_t(H)) throw std::invalid_argument("inside mask size does not match");
  NearestMap m;
  m.index.assign(size_t(W) * size_t(H), kNone);
  m.dist2.assign(size_t(W) * size_t(H), kNone);
  nearest_rows(inside, W, H, threads, [&](int y, const int64_t* xs, const auto* rows) {
    for (int x = 0; x < W; ++x) {
      const int64_t sx = xs[x];
      if (sx == kNone) continue;
      const size_t o = size_t(y) * size_t(W) + size_t(x);
      const int64_t sy = rows[sx];
      m.index[o] = sy * W + sx;
      m.dist2[o] = (x - sx) * (x - sx) + (sy - y) * (sy - y);
    }
  });
  return m;
}

ImageBuffer dilate(const ImageBuffer& src, const std::vector<uint8_t>& inside, int pixels, int threads) {
  const int W = src.width, H = src.height, C = src.channels;
  if (inside.size() != size_t(W) * size_t(H))
    throw std::invalid_argument("island mask is not the image's size");
  if (pixels < 0) throw std::invalid_argument("pixels must be >= 0");
  if (std::find_if(inside.begin(), inside.end(), [](uint8_t v) { return v != 0; }) == inside.end())
    return src;
  ImageBuffer dst = copy_buffer(src);
  if (pixels > 0) {
    const int64_t limit = int64_t(pixels) * pixels;
    nearest_rows(inside, W, H, threads, [&](int y, const int64_t* xs, const auto* rows) {
      const size_t row = size_t(y) * size_t(W);
      for (int x = 0; x < W; ++x) {
        const int64_t sx = xs[x];
        if (inside[row + size_t(x)] || sx == kNone) continue;
        const int64_t sy = rows[sx];
        if ((x - sx) * (x - sx) + (sy - y) * (sy - y) > limit) continue;
        const float* s = src.pixels.data() + (size_t(sy) * size_t(W) + size_t(sx)) * size_t(C);
        std::copy(s, s + C, dst.pixels.data() + (row + size_t(x)) * size_t(C));
      }
    });
    return dst;
  }
  // Push-pull: OIIO wants an alpha channel marking the known texels, with colour premultiplied (0 in holes).
  const oiio::Api& oiio = oiio_module("push-pull hole filling (dilate with pixels = 0)");
  std::vector<float> known;
  assign_large(known, size_t(W) * size_t(H) * size_t(C + 1));
  float* p = known.data();
  parallel_rows(
      0, H, threads,
      [&](int y0, int y1) {
        for (size_t i = size_t(y0) * size_t(W); i < size_t(y1) * size_t(W); ++i) {
          const bool k = inside[i] != 0;
          for (int c = 0; c < C; ++c)
            p[i * size_t(C + 1) + size_t(c)] = k ? src.pixels[i * size_t(C) + size_t(c)] : 0.f;
          p[i * size_t(C + 1) + size_t(C)] = k ? 1.f : 0.f;
        }
      },
      64);
  std::vector<float> filled;
  assign_large(filled, size_t(W) * size_t(H) * size_t(C + 1));
  oiio.fillholes_pushpull(known.data(), W, H, C + 1, filled.data(), threads);
  parallel_rows(
      0, H, threads,
      [&](int y0, int y1) {
        for (size_t i = size_t(y0) * size_t(W); i < size_t(y1) * size_t(W); ++i) {
          if (inside[i]) continue;  // island texels stay bit-exact
          for (int c = 0; c < C; ++c)
            dst.pixels[i * size_t(C) + size_t(c)] = filled[i * size_t(C + 1) + size_t(c)];
        }
      },
      64);
  return dst;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
