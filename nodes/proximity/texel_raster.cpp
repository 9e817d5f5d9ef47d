#include "proximity/texel_raster.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

namespace {

struct Candidate {
  int32_t udim;
  int bx, by;
  Texel texel;
  bool same_group(const Candidate& o) const { return udim == o.udim && bx == o.bx && by == o.by; }
  bool operator<(const Candidate& o) const {
    if (udim != o.udim) return udim < o.udim;
    if (by != o.by) return by < o.by;
    if (bx != o.bx) return bx < o.bx;
    if (texel.y != o.texel.y) return texel.y < o.texel.y;
    return texel.x < o.texel.x;
  }
};

// Texel centres inside triangle t (edges included), in group order; ownership is decided later.
void triangle_texels(uint32_t t, const glm::vec2& ua, const glm::vec2& ub, const glm::vec2& uc, int width,
                     int height, int block, std::vector<Candidate>& mine) {
  const double W = width, H = height;
  const glm::dvec2 a(ua), b(ub), c(uc);
  const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (!(std::abs(area) > 0.0) || !std::isfinite(area)) return;
  const double umin = std::min({a.x, b.x, c.x}), umax = std::max({a.x, b.x, c.x});
  const double vmin = std::min({a.y, b.y, c.y}), vmax = std::max({a.y, b.y, c.y});
  const int tu0 = std::max(0, int(std::floor(umin))), tu1 = std::min(9, int(std::floor(umax)));
  const int tv0 = std::max(0, int(std::floor(vmin))), tv1 = std::min(9, int(std::floor(vmax)));
  for (int tv = tv0; tv <= tv1; ++tv)
    for (int tu = tu0; tu <= tu1; ++tu) {
      const int udim = 1001 + tu + 10 * tv;
      const int x0 = std::max(0, int(std::ceil((umin - tu) * W - 0.5))),
                x1 = std::min(width - 1, int(std::floor((umax - tu) * W - 0.5)));
      const int y0 = std::max(0, int(std::ceil((tv + 1 - vmax) * H - 0.5))),
                y1 = std::min(height - 1, int(std::floor((tv + 1 - vmin) * H - 0.5)));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const glm::dvec2 p(tu + (x + 0.5) / W, tv + 1.0 - (y + 0.5) / H);
          // Barycentrics from signed sub-areas; inclusive of the edges (up to rounding).
          const double w1 = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / area;
          const double w2 = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / area;
          const double w0 = 1.0 - w1 - w2;
          const double eps = -1e-12;
          if (w0 < eps || w1 < eps || w2 < eps) continue;
          mine.push_back({udim, x / block, y / block,
                          Texel{t, float(w1), float(w2), glm::vec2(p), udim, uint16_t(x), uint16_t(y)}});
        }
    }
  std::sort(mine.begin(), mine.end());
}

}  // namespace

TexelSet rasterize_texels(const std::vector<glm::vec2>& uv, const std::vector<glm::uvec3>& triangles,
                          int width, int height, int block) {
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535)
    throw std::invalid_argument("texel resolution out of range");
  block = std::max(block, 1);
  TexelSet out;
  out.width = width, out.height = height;
  // Triangles are rasterized in parallel in batches; ownership (lowest triangle wins) is then
  // settled in triangle order, so the result does not depend on the thread count.
  const size_t nt = triangles.size(), batch = 4096;
  std::map<int, std::vector<uint8_t>> taken;  // per UDIM tile: texel already owned
  std::vector<std::vector<Candidate>> per(std::min(nt, batch));
  for (size_t b0 = 0; b0 < nt; b0 += batch) {
    const size_t b1 = std::min(nt, b0 + batch);
    tbb::parallel_for(tbb::blocked_range<size_t>(b0, b1, 16), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t t = r.begin(); t < r.end(); ++t) {
        const glm::uvec3 tri = triangles[t];
        per[t - b0].clear();
        triangle_texels(uint32_t(t), uv[tri.x], uv[tri.y], uv[tri.z], width, height, block, per[t - b0]);
      }
    });
    for (size_t t = b0; t < b1; ++t) {
      const std::vector<Candidate>& mine = per[t - b0];
      const Candidate* prev = nullptr;
      for (const Candidate& cand : mine) {
        auto& owner = taken[cand.udim];
        if (owner.empty()) owner.assign(size_t(width) * size_t(height), 0);
        uint8_t& o = owner[size_t(cand.texel.y) * size_t(width) + cand.texel.x];
        if (o) continue;
        o = 1;
        if (!prev || !cand.same_group(*prev))
          out.groups.push_back(
              {uint32_t(out.texels.size()), uint32_t(out.texels.size()), uint32_t(t), 1.f, 0.f, 1.f, 0.f});
        prev = &cand;
        TexelGroup& g = out.groups.back();
        const Texel& tx = cand.texel;
        g.b1_min = std::min(g.b1_min, tx.b1), g.b1_max = std::max(g.b1_max, tx.b1);
        g.b2_min = std::min(g.b2_min, tx.b2), g.b2_max = std::max(g.b2_max, tx.b2);
        out.texels.push_back(tx);
        g.end = uint32_t(out.texels.size());
      }
    }
  }
  return out;
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
