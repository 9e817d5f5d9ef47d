#include "image/island_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "image/parallel.h"

namespace texgraph::imaging {

namespace {

constexpr int kBandRows = 32;

struct Tri {
  double x[3], y[3];  // texel space: x = u * W, y = (1 - v) * H (rows, down)
  int32_t island;
  int bx0, by0, bx1, by1;  // texel bbox, inclusive
};

// Positive-area overlap of a triangle and the square [x0,x0+1] x [y0,y0+1] (separating axis theorem).
bool overlaps(const Tri& t, double x0, double y0) {
  const double x1 = x0 + 1, y1 = y0 + 1;
  const double tminx = std::min({t.x[0], t.x[1], t.x[2]}), tmaxx = std::max({t.x[0], t.x[1], t.x[2]});
  const double tminy = std::min({t.y[0], t.y[1], t.y[2]}), tmaxy = std::max({t.y[0], t.y[1], t.y[2]});
  if (tmaxx <= x0 || tminx >= x1 || tmaxy <= y0 || tminy >= y1) return false;
  for (int e = 0; e < 3; ++e) {
    const int a = e, b = (e + 1) % 3, o = (e + 2) % 3;
    const double nx = -(t.y[b] - t.y[a]), ny = t.x[b] - t.x[a];  // edge normal
    const double ta = nx * t.x[a] + ny * t.y[a];
    const double to = nx * t.x[o] + ny * t.y[o];
    const double tlo = std::min(ta, to), thi = std::max(ta, to);
    const double c0 = nx * x0 + ny * y0, c1 = nx * x1 + ny * y0, c2 = nx * x0 + ny * y1,
                 c3 = nx * x1 + ny * y1;
    const double blo = std::min({c0, c1, c2, c3}), bhi = std::max({c0, c1, c2, c3});
    if (thi <= blo || tlo >= bhi) return false;
  }
  return true;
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
  m.id.assign(size_t(W) * size_t(H), -1);
  // Priority per texel: (does not cover centre) << 32 | island; smallest wins.
  parallel_rows(
      0, H, threads,
      [&](int y0, int y1) {
        std::vector<uint64_t> prio(size_t(y1 - y0) * size_t(W), std::numeric_limits<uint64_t>::max());
        for (const Tri& t : tris) {
          if (t.by1 < y0 || t.by0 >= y1) continue;
          const int ya = std::max(t.by0, y0), yb = std::min(t.by1, y1 - 1);
          for (int y = ya; y <= yb; ++y)
            for (int x = t.bx0; x <= t.bx1; ++x) {
              if (!overlaps(t, x, y)) continue;
              const uint64_t p =
                  (uint64_t(covers_point(t, x + 0.5, y + 0.5) ? 0 : 1) << 32) | uint32_t(t.island);
              uint64_t& q = prio[size_t(y - y0) * size_t(W) + size_t(x)];
              q = std::min(q, p);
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

}  // namespace texgraph::imaging
