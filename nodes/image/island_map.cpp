#include "image/island_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "image/buffer.h"
#include "image/parallel.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

constexpr int kBandRows = 32;

struct Tri {
  double x[3], y[3];  // texel space: x = u * W, y = (1 - v) * H (rows, down)
  int32_t island;
  int bx0, by0, bx1, by1;  // texel bbox, inclusive
};

// The texel columns [xa, xb] of image row y that the triangle overlaps with positive area. The triangle
// is clipped to the row's slab [y, y+1]; if the clipped polygon has positive area, a texel overlaps it
// with positive area exactly when their open x-ranges intersect (a convex region's vertical cross-section
// is positive inside its x-range), i.e. floor(min x) <= x <= ceil(max x) - 1.
bool row_span(const Tri& t, int y, int W, int& xa, int& xb) {
  double px[8], py[8], qx[8], qy[8];
  int n = 3;
  for (int k = 0; k < 3; ++k) {
    px[k] = t.x[k];
    py[k] = t.y[k];
  }
  auto clip = [&](double bound, bool keep_above) {  // keeps y >= bound (keep_above) or y <= bound
    int m = 0;
    for (int k = 0; k < n; ++k) {
      const int l = (k + 1) % n;
      const double dk = keep_above ? py[k] - bound : bound - py[k];
      const double dl = keep_above ? py[l] - bound : bound - py[l];
      if (dk >= 0) {
        qx[m] = px[k];
        qy[m++] = py[k];
      }
      if ((dk >= 0) != (dl >= 0)) {
        const double f = dk / (dk - dl);
        qx[m] = px[k] + f * (px[l] - px[k]);
        qy[m++] = py[k] + f * (py[l] - py[k]);
      }
    }
    n = m;
    for (int k = 0; k < n; ++k) {
      px[k] = qx[k];
      py[k] = qy[k];
    }
  };
  clip(double(y), true);
  if (n < 3) return false;
  clip(double(y) + 1.0, false);
  if (n < 3) return false;
  double area = 0, mn = px[0], mx = px[0];
  for (int k = 0; k < n; ++k) {
    const int l = (k + 1) % n;
    area += px[k] * py[l] - px[l] * py[k];
    mn = std::min(mn, px[k]);
    mx = std::max(mx, px[k]);
  }
  if (!(std::abs(area) > 1e-12)) return false;
  xa = std::max(0, int(std::floor(mn)));
  xb = std::min(W - 1, int(std::ceil(mx)) - 1);
  return xa <= xb;
}

bool covers_point(const Tri& t, double px, double py) {
  double s[3];
  for (int e = 0; e < 3; ++e) {
    const int a = e, b = (e + 1) % 3;
    s[e] = (t.x[b] - t.x[a]) * (py - t.y[a]) - (t.y[b] - t.y[a]) * (px - t.x[a]);
  }
  return (s[0] >= 0 && s[1] >= 0 && s[2] >= 0) || (s[0] <= 0 && s[1] <= 0 && s[2] <= 0);
}

}  // namespace

IslandMap rasterize_islands(const UvLayout& layout, int W, int H, int udim, int threads) {
  if (W <= 0 || H <= 0) throw std::invalid_argument("resolution must be positive");
  if (!layout.island.empty() && layout.island.size() != layout.triangles.size())
    throw std::invalid_argument("layout has " + std::to_string(layout.island.size()) + " island ids for " +
                                std::to_string(layout.triangles.size()) + " triangles");
  const int tu = (udim - 1001) % 10, tv = (udim - 1001) / 10;
  std::vector<Tri> tris;
  tris.reserve(layout.triangles.size());
  for (size_t i = 0; i < layout.triangles.size(); ++i) {
    const glm::uvec3 t = layout.triangles[i];
    Tri r;
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= layout.uv.size())
        throw std::invalid_argument("layout triangle " + std::to_string(i) + " has vertex index " +
                                    std::to_string(t[k]) + " >= " + std::to_string(layout.uv.size()));
      const glm::vec2 uv = layout.uv[t[k]];
      r.x[k] = (double(uv.x) - tu) * W;
      r.y[k] = (1.0 - (double(uv.y) - tv)) * H;
      finite = finite && std::isfinite(r.x[k]) && std::isfinite(r.y[k]);
    }
    if (!finite) continue;
    r.island = layout.island.empty() ? int32_t(i) : int32_t(layout.island[i]);
    const double mnx = std::min({r.x[0], r.x[1], r.x[2]}), mxx = std::max({r.x[0], r.x[1], r.x[2]});
    const double mny = std::min({r.y[0], r.y[1], r.y[2]}), mxy = std::max({r.y[0], r.y[1], r.y[2]});
    if (mxx <= 0 || mny >= H || mxy <= 0 || mnx >= W) continue;
    r.bx0 = std::max(0, int(std::floor(mnx)));
    r.bx1 = std::min(W - 1, int(std::ceil(mxx)) - 1);
    r.by0 = std::max(0, int(std::floor(mny)));
    r.by1 = std::min(H - 1, int(std::ceil(mxy)) - 1);
    if (r.bx1 < r.bx0 || r.by1 < r.by0) continue;
    tris.push_back(r);
  }

  IslandMap m;
  m.width = W;
  m.height = H;
  assign_large(m.id, size_t(W) * size_t(H), int32_t(-1));
  // Priority per texel: (does not cover centre) << 32 | island; smallest wins.
  parallel_rows(
      0, H, threads,
      [&](int y0, int y1) {
        std::vector<uint64_t> prio(size_t(y1 - y0) * size_t(W), std::numeric_limits<uint64_t>::max());
        for (const Tri& t : tris) {
          if (t.by1 < y0 || t.by0 >= y1) continue;
          const int ya = std::max(t.by0, y0), yb = std::min(t.by1, y1 - 1);
          for (int y = ya; y <= yb; ++y) {
            int xa, xb;
            if (!row_span(t, y, W, xa, xb)) continue;
            uint64_t* q = prio.data() + size_t(y - y0) * size_t(W);
            for (int x = xa; x <= xb; ++x) {
              const uint64_t p =
                  (uint64_t(covers_point(t, x + 0.5, y + 0.5) ? 0 : 1) << 32) | uint32_t(t.island);
              q[x] = std::min(q[x], p);
            }
          }
        }
        for (int y = y0; y < y1; ++y)
          for (int x = 0; x < W; ++x) {
            const uint64_t q = prio[size_t(y - y0) * size_t(W) + size_t(x)];
            if (q != std::numeric_limits<uint64_t>::max())
              m.id[size_t(y) * size_t(W) + size_t(x)] = int32_t(uint32_t(q & 0xffffffffu));
          }
      },
      kBandRows);
  return m;
}

std::vector<IslandBox> island_boxes(const IslandMap& m, int threads) {
  const int chunk = 64;
  const size_t nchunks = chunk_count(size_t(m.height), chunk);
  std::vector<std::map<int32_t, IslandBox>> part(nchunks);
  parallel_chunks(size_t(m.height), chunk, threads, [&](size_t ci, size_t lo, size_t hi) {
    auto& boxes = part[ci];
    for (size_t y = lo; y < hi; ++y) {
      const int32_t* row = m.id.data() + y * size_t(m.width);
      // Runs of one id update the box once.
      for (int x = 0; x < m.width;) {
        const int32_t id = row[x];
        int e = x + 1;
        while (e < m.width && row[e] == id) ++e;
        if (id >= 0) {
          auto [it, fresh] = boxes.try_emplace(id, IslandBox{id, x, int(y), e, int(y) + 1});
          if (!fresh) {
            IslandBox& b = it->second;
            b.x0 = std::min(b.x0, x);
            b.x1 = std::max(b.x1, e);
            b.y1 = std::max(b.y1, int(y) + 1);
          }
        }
        x = e;
      }
    }
  });
  std::map<int32_t, IslandBox> all;
  for (auto& boxes : part)
    for (auto& [id, b] : boxes) {
      auto [it, fresh] = all.try_emplace(id, b);
      if (!fresh) {
        IslandBox& a = it->second;
        a.x0 = std::min(a.x0, b.x0);
        a.y0 = std::min(a.y0, b.y0);
        a.x1 = std::max(a.x1, b.x1);
        a.y1 = std::max(a.y1, b.y1);
      }
    }
  std::vector<IslandBox> out;
  for (auto& [id, b] : all) out.push_back(b);
  return out;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
