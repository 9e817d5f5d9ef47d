#include "scene/uv_generate.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

#include "scene/uv_flatten.h"
#include "scene/uv_pack.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// One id per distinct (group, position) over the exact float bits, -0 welded to +0.
std::vector<uint32_t> weld_positions(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& group) {
  struct Key {
    uint32_t w[4];
    uint32_t vertex;
  };
  std::vector<Key> keys(pos.size());
  for (size_t i = 0; i < pos.size(); ++i) {
    float f[3] = {pos[i].x, pos[i].y, pos[i].z};
    for (float& x : f)
      if (x == 0.f) x = 0.f;
    keys[i].w[0] = group.empty() ? 0 : group[i];
    std::memcpy(keys[i].w + 1, f, sizeof f);
    keys[i].vertex = uint32_t(i);
  }
  auto less = [](const Key& a, const Key& b) {
    return std::lexicographical_compare(a.w, a.w + 4, b.w, b.w + 4);
  };
  tbb::parallel_sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) {
    return less(a, b) || (!less(b, a) && a.vertex < b.vertex);
  });
  std::vector<uint32_t> id(pos.size());
  uint32_t next = 0;
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && less(keys[i - 1], keys[i])) ++next;
    id[keys[i].vertex] = next;
  }
  return id;
}

// The surface as charting sees it: welded corners, unit face normals, face areas and, per triangle
// edge k (corner k to corner k + 1), the triangle across it when the two join smoothly.
struct Surface {
  const std::vector<glm::vec3>* positions = nullptr;
  const std::vector<glm::uvec3>* triangles = nullptr;
  std::vector<glm::uvec3> weld;
  std::vector<glm::dvec3> normal;
  std::vector<double> area;
  std::vector<uint32_t> across;  // 3 per triangle, kNone at seams and borders
  glm::dvec3 corner(uint32_t t, int k) const { return glm::dvec3((*positions)[(*triangles)[t][k]]); }
};

Surface build_surface(const std::vector<glm::vec3>& pos, const std::vector<glm::uvec3>& tris,
                      const std::vector<uint32_t>& group, double sharp_angle) {
  Surface s;
  s.positions = &pos;
  s.triangles = &tris;
  const std::vector<uint32_t> w = weld_positions(pos, group);
  const size_t nt = tris.size();
  s.weld.resize(nt);
  s.normal.resize(nt);
  s.area.resize(nt);
  for (size_t t = 0; t < nt; ++t) {
    s.weld[t] = {w[tris[t].x], w[tris[t].y], w[tris[t].z]};
    const glm::dvec3 n = glm::cross(s.corner(uint32_t(t), 1) - s.corner(uint32_t(t), 0),
                                    s.corner(uint32_t(t), 2) - s.corner(uint32_t(t), 0));
    const double len = glm::length(n);
    s.area[t] = 0.5 * len;
    s.normal[t] = len > 0 ? n / len : glm::dvec3(0);
  }
  // Edges as (low weld, high weld, triangle, edge); an edge joins two triangles when exactly two
  // use it, in opposite directions (consistent orientation) and their normals are within the angle.
  struct Edge {
    uint32_t a, b, t, k;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * nt);
  for (uint32_t t = 0; t < nt; ++t)
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t a = s.weld[t][int(k)], b = s.weld[t][int((k + 1) % 3)];
      if (a != b) edges.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  tbb::parallel_sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return std::tie(x.a, x.b, x.t, x.k) < std::tie(y.a, y.b, y.t, y.k);
  });
  s.across.assign(3 * nt, kNone);
  const double cos_sharp = std::cos(sharp_angle * M_PI / 180);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
    if (j - i == 2) {
      const Edge& e = edges[i];
      const Edge& f = edges[i + 1];
      const bool e_forward = s.weld[e.t][int(e.k)] == e.a, f_forward = s.weld[f.t][int(f.k)] == f.a;
      if (e.t != f.t && e_forward != f_forward && glm::dot(s.normal[e.t], s.normal[f.t]) >= cos_sharp) {
        s.across[3 * e.t + e.k] = f.t;
        s.across[3 * f.t + f.k] = e.t;
      }
    }
    i = j;
  }
  return s;
}

// Region growing from the lowest unassigned triangle, nearest normals first, within the chart angle.
std::vector<uint32_t> grow_charts(const Surface& s, double chart_angle, uint32_t& count) {
  const size_t nt = s.normal.size();
  std::vector<uint32_t> chart(nt, kNone);
  const double cos_chart = std::cos(chart_angle * M_PI / 180);
  using Item = std::pair<double, uint32_t>;  // (1 - cos, triangle): smallest first, ties by index
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> front;
  std::vector<glm::dvec3> seed_normal;
  count = 0;
  for (uint32_t seed = 0; seed < nt; ++seed) {
    if (chart[seed] != kNone) continue;
    const glm::dvec3 n0 = s.normal[seed];
    front.push({0.0, seed});
    while (!front.empty()) {
      const uint32_t t = front.top().second;
      front.pop();
      if (chart[t] != kNone) continue;
      chart[t] = count;
      for (int k = 0; k < 3; ++k) {
        const uint32_t u = s.across[3 * t + uint32_t(k)];
        if (u == kNone || chart[u] != kNone) continue;
        const double c = glm::dot(s.normal[u], n0);
        if (c >= cos_chart) front.push({1 - c, u});
      }
    }
    ++count;
    seed_normal.push_back(n0);
  }
  // Growth leaves ragged borders (a triangle poking into its neighbour chart): a triangle with two of
  // its three neighbours in one other chart moves there when that chart's angle allows. A few passes
  // in index order; a chart this disconnects is split into its pieces when flattened.
  for (int pass = 0; pass < 4; ++pass) {
    bool moved = false;
    for (uint32_t t = 0; t < nt; ++t) {
      uint32_t n[3];
      for (int k = 0; k < 3; ++k) {
        const uint32_t u = s.across[3 * t + uint32_t(k)];
        n[k] = u == kNone ? kNone : chart[u];
      }
      for (int k = 0; k < 3; ++k) {
        const uint32_t c = n[k];
        if (c == kNone || c == chart[t] || (c != n[(k + 1) % 3] && c != n[(k + 2) % 3])) continue;
        if (glm::dot(s.normal[t], seed_normal[c]) < cos_chart) continue;
        chart[t] = c;
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  return chart;
}

// A flattened piece of a chart: its triangles, the layout vertex of each corner, and per vertex
// the input vertex it copies and its UV (in scene units once scaled).
struct Piece {
  std::vector<uint32_t> tris;
  std::vector<uint32_t> corner;  // 3 per triangle, index into source / uv
  std::vector<uint32_t> source;
  std::vector<glm::dvec2> uv;
  double area3 = 0;
};

double signed_area(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

// True when two of the segments cross or overlap (segments sharing an end point are not tested
// against each other at that point: they meet there by construction).
bool segments_cross(const std::vector<glm::dvec2>& uv,
                    const std::vector<std::pair<uint32_t, uint32_t>>& seg) {
  std::vector<size_t> order(seg.size());
  std::iota(order.begin(), order.end(), size_t(0));
  auto xlo = [&](size_t i) { return std::min(uv[seg[i].first].x, uv[seg[i].second].x); };
  auto xhi = [&](size_t i) { return std::max(uv[seg[i].first].x, uv[seg[i].second].x); };
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return xlo(a) < xlo(b) || (xlo(a) == xlo(b) && a < b); });
  auto orient = [&](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    const double d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    return (d > 0) - (d < 0);
  };
  for (size_t oi = 0; oi < order.size(); ++oi) {
    const size_t i = order[oi];
    const double hi = xhi(i);
    const glm::dvec2 p = uv[seg[i].first], q = uv[seg[i].second];
    const double ylo = std::min(p.y, q.y), yhi = std::max(p.y, q.y);
    for (size_t oj = oi + 1; oj < order.size() && xlo(order[oj]) <= hi; ++oj) {
      const size_t j = order[oj];
      const glm::dvec2 r = uv[seg[j].first], t = uv[seg[j].second];
      if (std::max(r.y, t.y) < ylo || std::min(r.y, t.y) > yhi) continue;
      const bool shared = seg[i].first == seg[j].first || seg[i].first == seg[j].second ||
                          seg[i].second == seg[j].first || seg[i].second == seg[j].second;
      if (shared) {
        // Adjacent segments only collide when they fold back onto each other.
        const uint32_t common =
            (seg[i].first == seg[j].first || seg[i].first == seg[j].second) ? seg[i].first : seg[i].second;
        const glm::dvec2 c = uv[common];
        const glm::dvec2 a = uv[seg[i].first == common ? seg[i].second : seg[i].first];
        const glm::dvec2 b = uv[seg[j].first == common ? seg[j].second : seg[j].first];
        if (orient(c, a, b) == 0 && glm::dot(a - c, b - c) > 0) return true;
        continue;
      }
      const int o1 = orient(p, q, r), o2 = orient(p, q, t), o3 = orient(r, t, p), o4 = orient(r, t, q);
      if (o1 != o2 && o3 != o4) return true;
      if (o1 == 0 && o2 == 0 && o3 == 0 && o4 == 0) {  // collinear: overlap along the line?
        const glm::dvec2 d = q - p;
        const double s0 = glm::dot(r - p, d), s1 = glm::dot(t - p, d), l = glm::dot(d, d);
        if (std::max(s0, s1) >= 0 && std::min(s0, s1) <= l) return true;
      }
    }
  }
  return false;
}

// Flattens one set of triangles of a chart, splitting it until every piece maps one-to-one.
class ChartFlattener {
 public:
  ChartFlattener(const Surface& s, const std::vector<uint32_t>& chart, std::vector<uint32_t>& label,
                 std::vector<uint32_t>& slot, size_t max_triangles)
      : s_(s), chart_(chart), label_(label), slot_(slot), max_triangles_(max_triangles) {}

  void run(std::vector<uint32_t> tris, std::vector<Piece>& out) {
    for (auto& component : components(std::move(tris))) flatten(std::move(component), out);
  }

 private:
  const Surface& s_;
  const std::vector<uint32_t>& chart_;
  std::vector<uint32_t>& label_;  // per triangle: which working set it is in (this chart's only)
  std::vector<uint32_t>& slot_;   // per triangle: its index in that set
  size_t max_triangles_;
  uint32_t next_label_ = 0;

  void claim(const std::vector<uint32_t>& tris) {
    const uint32_t l = next_label_++;
    for (uint32_t i = 0; i < tris.size(); ++i) label_[tris[i]] = l, slot_[tris[i]] = i;
  }
  uint32_t inside(uint32_t t, int k) const {
    const uint32_t u = s_.across[3 * t + uint32_t(k)];
    // The chart test first: another chart's labels belong to another thread.
    return u != kNone && chart_[u] == chart_[t] && label_[u] == label_[t] ? u : kNone;
  }

  std::vector<std::vector<uint32_t>> components(std::vector<uint32_t> tris) {
    claim(tris);
    UnionFind uf(tris.size());
    for (uint32_t i = 0; i < tris.size(); ++i)
      for (int k = 0; k < 3; ++k)
        if (const uint32_t u = inside(tris[i], k); u != kNone) uf.unite(i, slot_[u]);
    std::vector<uint32_t> id(tris.size(), kNone);
    std::vector<std::vector<uint32_t>> out;
    for (uint32_t i = 0; i < tris.size(); ++i) {
      const uint32_t r = uf.find(i);
      if (id[r] == kNone) id[r] = uint32_t(out.size()), out.emplace_back();
      out[id[r]].push_back(tris[i]);
    }
    return out;
  }

  void flatten(std::vector<uint32_t> tris, std::vector<Piece>& out) {
    claim(tris);
    Piece piece;
    if (tris.size() <= std::max<size_t>(max_triangles_, 1) && try_flatten(tris, piece)) {
      out.push_back(std::move(piece));
      return;
    }
    // Split at the median along the longest extent of the triangles' centroids.
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    std::vector<glm::dvec3> centroid(tris.size());
    for (size_t i = 0; i < tris.size(); ++i) {
      centroid[i] = (s_.corner(tris[i], 0) + s_.corner(tris[i], 1) + s_.corner(tris[i], 2)) / 3.0;
      lo = glm::min(lo, centroid[i]), hi = glm::max(hi, centroid[i]);
    }
    const glm::dvec3 ext = hi - lo;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
    std::vector<uint32_t> order(tris.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
      return centroid[a][axis] < centroid[b][axis] ||
             (centroid[a][axis] == centroid[b][axis] && tris[a] < tris[b]);
    });
    std::vector<uint32_t> half[2];
    for (size_t i = 0; i < order.size(); ++i) half[i < order.size() / 2 ? 0 : 1].push_back(tris[order[i]]);
    for (auto& h : half) {
      std::sort(h.begin(), h.end());
      for (auto& component : components(std::move(h))) flatten(std::move(component), out);
    }
  }

  // Corners of the set joined into vertices across the set's inner edges; LSCM; checks.
  bool try_flatten(const std::vector<uint32_t>& tris, Piece& piece) {
    const size_t n = tris.size();
    UnionFind uf(3 * n);
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t t = tris[i];
      for (int k = 0; k < 3; ++k) {
        const uint32_t u = inside(t, k);
        if (u == kNone) continue;
        const uint32_t j = slot_[u];
        for (int e = 0; e < 2; ++e) {
          const uint32_t w = s_.weld[t][(k + e) % 3];
          for (int m = 0; m < 3; ++m)
            if (s_.weld[u][m] == w) uf.unite(3 * i + uint32_t((k + e) % 3), 3 * j + uint32_t(m));
        }
      }
    }
    piece.tris = tris;
    piece.corner.assign(3 * n, kNone);
    std::vector<uint32_t> vertex_of_root(3 * n, kNone);
    std::vector<glm::dvec3> pos;
    for (uint32_t c = 0; c < 3 * n; ++c) {
      const uint32_t r = uf.find(c);
      if (vertex_of_root[r] == kNone) {
        vertex_of_root[r] = uint32_t(piece.source.size());
        piece.source.push_back((*s_.triangles)[tris[c / 3]][int(c % 3)]);
        pos.push_back(s_.corner(tris[c / 3], int(c % 3)));
      }
      piece.corner[c] = vertex_of_root[r];
    }
    for (uint32_t t : tris) piece.area3 += s_.area[t];

    if (n == 1) {  // a single triangle: its exact shape
      const glm::dvec3 e1 = pos[1] - pos[0], e2 = pos[2] - pos[0];
      const double l1 = glm::length(e1);
      const glm::dvec3 x = l1 > 0 ? e1 / l1 : glm::dvec3(1, 0, 0);
      piece.uv = {{0, 0}, {l1, 0}, {glm::dot(e2, x), glm::length(glm::cross(x, e2))}};
      return true;
    }
    std::vector<glm::uvec3> local(n);
    for (uint32_t i = 0; i < n; ++i)
      local[i] = {piece.corner[3 * i], piece.corner[3 * i + 1], piece.corner[3 * i + 2]};
    if (!flatten_lscm(pos, local, piece.uv)) return false;

    // Orientation preserved on every triangle that has an area (degenerate ones have none to keep).
    double uv_area = 0;
    for (const glm::uvec3& t : local) uv_area += signed_area(piece.uv[t.x], piece.uv[t.y], piece.uv[t.z]);
    if (!(std::abs(uv_area) > 0) || !(piece.area3 > 0)) return false;
    if (uv_area < 0)
      for (glm::dvec2& p : piece.uv) p.x = -p.x;
    const double to_scene = std::sqrt(piece.area3 / std::abs(uv_area));
    for (glm::dvec2& p : piece.uv) p *= to_scene;
    for (uint32_t i = 0; i < n; ++i) {
      const glm::uvec3 t = local[i];
      const double a = signed_area(piece.uv[t.x], piece.uv[t.y], piece.uv[t.z]);
      if (s_.area[tris[i]] > 1e-9 * piece.area3 && !(a > 1e-6 * s_.area[tris[i]])) return false;
    }
    // With every triangle kept the right way round, the map is one-to-one when the borders do not cross.
    std::vector<std::pair<uint32_t, uint32_t>> border;
    for (uint32_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        if (inside(tris[i], k) == kNone) border.emplace_back(local[i][k], local[i][(k + 1) % 3]);
    return !segments_cross(piece.uv, border);
  }
};

}  // namespace

GeneratedUvs generate_uvs(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                          const std::vector<uint32_t>& weld_group, const UvGenerateOptions& options) {
  for (const glm::vec3& p : positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("non-finite vertex position");
  for (const glm::uvec3& t : triangles)
    if (t.x >= positions.size() || t.y >= positions.size() || t.z >= positions.size())
      throw std::invalid_argument("triangle index out of range");
  if (!weld_group.empty() && weld_group.size() != positions.size())
    throw std::invalid_argument("weld groups differ in count from the vertices");

  const Surface surface = build_surface(positions, triangles, weld_group, options.sharp_angle);
  uint32_t chart_count = 0;
  const std::vector<uint32_t> chart = grow_charts(surface, options.chart_angle, chart_count);
  std::vector<uint32_t> first(size_t(chart_count) + 1, 0), members(triangles.size());
  for (uint32_t c : chart) ++first[c + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  {
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    for (uint32_t t = 0; t < triangles.size(); ++t) members[fill[chart[t]]++] = t;
  }

  // Charts are independent: each writes only its own triangles' entries of label and slot, and its
  // own list of pieces, so the result does not depend on scheduling.
  std::vector<std::vector<Piece>> pieces(chart_count);
  std::vector<uint32_t> label(triangles.size()), slot(triangles.size());
  tbb::parallel_for(
      tbb::blocked_range<uint32_t>(0, chart_count, 1), [&](const tbb::blocked_range<uint32_t>& r) {
        for (uint32_t c = r.begin(); c != r.end(); ++c) {
          ChartFlattener f(surface, chart, label, slot, options.max_chart_triangles);
          f.run(std::vector<uint32_t>(members.begin() + first[c], members.begin() + first[c + 1]), pieces[c]);
        }
      });

  std::vector<Piece*> all;
  for (auto& list : pieces)
    for (Piece& p : list) all.push_back(&p);
  std::vector<glm::dvec2> sizes(all.size());
  tbb::parallel_for(size_t(0), all.size(),
                    [&](size_t i) { sizes[i] = orient_to_bounding_rectangle(all[i]->uv); });
  const RectanglePacking packing = pack_rectangles(sizes, options.padding);

  GeneratedUvs out;
  out.chart_count = uint32_t(all.size());
  out.uv_per_unit = packing.scale;
  out.triangles.resize(triangles.size());
  out.chart.resize(triangles.size());
  for (size_t i = 0; i < all.size(); ++i) {
    const Piece& p = *all[i];
    const uint32_t base = uint32_t(out.source_vertex.size());
    out.source_vertex.insert(out.source_vertex.end(), p.source.begin(), p.source.end());
    for (const glm::dvec2& q : p.uv)
      out.uv.push_back(glm::vec2(packing.position[i] +
                                 (packing.turned[i] ? turn_in_rectangle(q, sizes[i]) : q) * packing.scale));
    for (size_t k = 0; k < p.tris.size(); ++k) {
      out.triangles[p.tris[k]] = {base + p.corner[3 * k], base + p.corner[3 * k + 1],
                                  base + p.corner[3 * k + 2]};
      out.chart[p.tris[k]] = uint32_t(i);
    }
  }
  return out;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
