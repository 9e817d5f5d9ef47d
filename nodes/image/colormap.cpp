#include "image/colormap.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "image/buffer.h"
#include "image/colormaps_data.h"
#include "image/parallel.h"
#include "image/srgb.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

const colormaps::Poly6* poly_of(ColormapName m) {
  switch (m) {
    case ColormapName::Viridis:
      return &colormaps::kViridis;
    case ColormapName::Inferno:
      return &colormaps::kInferno;
    case ColormapName::Magma:
      return &colormaps::kMagma;
    case ColormapName::Turbo:
      return &colormaps::kTurbo;
    case ColormapName::Thesis:
      break;
  }
  return nullptr;
}

constexpr size_t kChunk = size_t(1) << 20;  // texels per reduction chunk

// Visits the positive channel-0 values of all tiles in fixed chunks: f(chunk_id, values, stride, count).
template <class F>
void for_tile_chunks(const std::vector<const ImageBuffer*>& tiles, int threads, F&& f) {
  size_t base = 0;
  for (const ImageBuffer* t : tiles) {
    const size_t n = size_t(t->width) * size_t(t->height);
    const int C = t->channels;
    parallel_chunks(n, kChunk, threads, [&](size_t ci, size_t lo, size_t hi) {
      f(base + ci, t->pixels.data() + lo * size_t(C), size_t(C), hi - lo);
    });
    base += chunk_count(n, kChunk);
  }
}

size_t total_chunks(const std::vector<const ImageBuffer*>& tiles) {
  size_t n = 0;
  for (const ImageBuffer* t : tiles) n += chunk_count(size_t(t->width) * size_t(t->height), kChunk);
  return n;
}

// Exact rank selection over positive floats by their bit patterns (monotonic for positive floats): a
// histogram of the high 16 bits picks the bucket, a histogram of the low 16 bits inside it the value.
double select_rank(const std::vector<const ImageBuffer*>& tiles, double p, int threads) {
  const size_t nch = total_chunks(tiles);
  std::vector<std::vector<uint32_t>> hist(nch);
  for_tile_chunks(tiles, threads, [&](size_t ci, const float* v, size_t stride, size_t n) {
    std::vector<uint32_t> h(65536, 0);
    for (size_t i = 0; i < n; ++i) {
      const float x = v[i * stride];
      if (x > 0.f && std::isfinite(x)) ++h[std::bit_cast<uint32_t>(x) >> 16];
    }
    hist[ci] = std::move(h);
  });
  std::vector<uint64_t> high(65536, 0);
  for (const auto& h : hist)
    for (size_t b = 0; b < 65536; ++b) high[b] += h[b];
  uint64_t n = 0;
  for (uint64_t c : high) n += c;
  if (n == 0) return 0.0;
  const uint64_t rank = std::clamp<uint64_t>(uint64_t(std::ceil(p / 100.0 * double(n))), 1, n);  // 1-based
  uint64_t below = 0;
  uint32_t bucket = 0;
  for (; bucket < 65536; ++bucket) {
    if (below + high[bucket] >= rank) break;
    below += high[bucket];
  }
  for_tile_chunks(tiles, threads, [&](size_t ci, const float* v, size_t stride, size_t cnt) {
    std::vector<uint32_t>& h = hist[ci];
    std::fill(h.begin(), h.end(), 0u);
    for (size_t i = 0; i < cnt; ++i) {
      const float x = v[i * stride];
      if (!(x > 0.f && std::isfinite(x))) continue;
      const uint32_t b = std::bit_cast<uint32_t>(x);
      if ((b >> 16) == bucket) ++h[b & 0xffffu];
    }
  });
  uint32_t low = 0;
  for (uint64_t acc = below; low < 65536; ++low) {
    uint64_t c = 0;
    for (const auto& h : hist) c += h[low];
    if (acc + c >= rank) break;
    acc += c;
  }
  return double(std::bit_cast<float>((bucket << 16) | low));
}

}  // namespace

std::array<float, 3> colormap_display(ColormapName m, float t) {
  t = std::clamp(t, 0.f, 1.f);
  if (m == ColormapName::Thesis) return {t, 1.f - t, 0.f};
  const colormaps::Poly6& p = *poly_of(m);
  std::array<float, 3> rgb;
  for (int c = 0; c < 3; ++c) {
    double v = p.c[6][c];
    for (int k = 5; k >= 0; --k) v = p.c[k][c] + double(t) * v;
    rgb[size_t(c)] = float(std::clamp(v, 0.0, 1.0));
  }
  return rgb;
}

double normalization(const std::vector<const ImageBuffer*>& tiles, Normalize mode, double percentile,
                     double fixed, int threads) {
  if (mode == Normalize::Fixed) return fixed;
  if (mode == Normalize::Percentile) return select_rank(tiles, std::clamp(percentile, 0.0, 100.0), threads);
  std::vector<float> part(total_chunks(tiles), 0.f);
  for_tile_chunks(tiles, threads, [&](size_t ci, const float* v, size_t stride, size_t n) {
    float m = 0.f;
    for (size_t i = 0; i < n; ++i) {
      const float x = v[i * stride];
      if (x > m && std::isfinite(x)) m = x;
    }
    part[ci] = m;
  });
  float m = 0.f;
  for (float x : part) m = std::max(m, x);
  return m;
}

ImageBuffer colormap(const ImageBuffer& src, ColormapName map, double norm, int threads) {
  ImageBuffer dst = make_buffer(src.width, src.height, 4);
  const int C = src.channels;
  const size_t W = size_t(src.width);
  // t = value / norm by division (not a reciprocal product) so value == norm gives exactly 1.
  const float fnorm = norm > 0 ? float(norm) : std::numeric_limits<float>::infinity();
  const bool thesis = map == ColormapName::Thesis;
  parallel_rows(
      0, src.height, threads,
      [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* in = src.pixels.data() + size_t(y) * W * size_t(C);
          float* out = dst.pixels.data() + size_t(y) * W * 4;
          for (size_t x = 0; x < W; ++x) {
            const float v = in[x * size_t(C)];
            if (!(v > 0.f)) continue;  // already (0, 0, 0, 0)
            const float t = std::min(v / fnorm, 1.f);
            if (thesis) {
              out[4 * x] = srgb_to_linear(t);
              out[4 * x + 1] = srgb_to_linear(1.f - t);
            } else {
              const auto rgb = colormap_display(map, t);
              for (int c = 0; c < 3; ++c) out[4 * x + size_t(c)] = srgb_to_linear(rgb[size_t(c)]);
            }
            out[4 * x + 3] = 1.f;
          }
        }
      },
      32);
  return dst;
}

bool apply_contact_mask(ImageBuffer& rgba, const ImageBuffer& mask) {
  if (mask.width != rgba.width || mask.height != rgba.height || rgba.channels != 4 || mask.channels < 1)
    return false;
  for (int y = 0; y < rgba.height; ++y)
    for (int x = 0; x < rgba.width; ++x)
      if (!(mask.at(x, y, 0) > 0))
        for (int c = 0; c < 4; ++c) rgba.at(x, y, c) = 0.f;
  return true;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
