#include "image/scratch_surface.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <stdexcept>
#include <utility>

#include "image/texel_density.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

std::array<double, 3> barycentric(const SurfaceTriangle& t, glm::dvec2 p) {
  const glm::dvec2 r = p - t.px[0];
  const double b1 = glm::dot(t.inv_edges[0], r), b2 = glm::dot(t.inv_edges[1], r);
  return {1.0 - b1 - b2, b1, b2};
}

glm::dvec3 to_world(const SurfaceTriangle& t, glm::dvec2 v) {
  return t.jacobian[0] * v.x + t.jacobian[1] * v.y;
}

// The pixel-space direction whose world image is v's projection onto the triangle's plane.
glm::dvec2 to_pixels(const SurfaceTriangle& t, glm::dvec3 v) {
  const glm::dvec3 f1 = t.world[1] - t.world[0], f2 = t.world[2] - t.world[0];
  const double g11 = glm::dot(f1, f1), g12 = glm::dot(f1, f2), g22 = glm::dot(f2, f2);
  const double det = g11 * g22 - g12 * g12;
  const double r1 = glm::dot(f1, v), r2 = glm::dot(f2, v);
  const double a = (g22 * r1 - g12 * r2) / det, b = (g11 * r2 - g12 * r1) / det;
  return a * (t.px[1] - t.px[0]) + b * (t.px[2] - t.px[0]);
}

glm::dvec3 across(glm::dvec3 v, glm::dvec3 unit_edge) {
  const glm::dvec3 p = v - glm::dot(v, unit_edge) * unit_edge;
  const double n = glm::length(p);
  return n > 0 ? p / n : glm::dvec3(0.0);
}

}  // namespace

double world_per_pixel(const SurfaceTriangle& t, glm::dvec2 dir) { return glm::length(to_world(t, dir)); }

ScratchSurface make_scratch_surface(const std::vector<glm::vec3>& positions,
                                    const std::vector<glm::uvec3>& mesh_triangles, const UvLayout& layout,
                                    int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("resolution must be positive");
  const std::vector<double> island = island_world_per_uv(positions, mesh_triangles, layout);
  ScratchSurface s;
  s.width = width;
  s.height = height;
  const size_t n = mesh_triangles.size();
  s.triangles.resize(n);
  // One id per distinct world position: glTF and OBJ split vertices at UV seams, the positions stay equal.
  std::map<std::array<float, 3>, uint32_t> weld;
  std::vector<std::array<uint32_t, 3>> welded(n);
  for (size_t i = 0; i < n; ++i) {
    SurfaceTriangle& t = s.triangles[i];
    bool in_tile = true;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 w = positions[mesh_triangles[i][k]];
      const glm::vec2 uv = layout.uv[layout.triangles[i][k]];
      t.world[size_t(k)] = glm::dvec3(w);
      t.px[size_t(k)] = {double(uv.x) * width, (1.0 - double(uv.y)) * height};
      in_tile = in_tile && uv.x >= 0.f && uv.x <= 1.f && uv.y >= 0.f && uv.y <= 1.f;
      welded[i][size_t(k)] =
          weld.emplace(std::array<float, 3>{w.x, w.y, w.z}, uint32_t(weld.size())).first->second;
    }
    const size_t id = layout.island.empty() ? i : size_t(layout.island[i]);
    t.world_per_uv = id < island.size() ? island[id] : 0.0;
    const glm::dvec2 e1 = t.px[1] - t.px[0], e2 = t.px[2] - t.px[0];
    const double det = e1.x * e2.y - e2.x * e1.y;
    const glm::dvec3 f1 = t.world[1] - t.world[0], f2 = t.world[2] - t.world[0];
    t.valid =
        in_tile && std::abs(det) > 1e-12 && glm::length(glm::cross(f1, f2)) > 1e-20 && t.world_per_uv > 0;
    if (!t.valid) continue;
    t.inv_edges = {glm::dvec2(e2.y, -e2.x) / det, glm::dvec2(-e1.y, e1.x) / det};
    t.jacobian = {f1 * t.inv_edges[0].x + f2 * t.inv_edges[1].x,
                  f1 * t.inv_edges[0].y + f2 * t.inv_edges[1].y};
    s.max_world_per_uv = std::max(s.max_world_per_uv, t.world_per_uv);
  }
  // Edges by their welded end points; each triangle's neighbour is the lowest other triangle on the edge.
  std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<uint32_t, uint8_t>>> edges;
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = welded[i][size_t(k)], b = welded[i][size_t((k + 1) % 3)];
      edges[{std::min(a, b), std::max(a, b)}].push_back({uint32_t(i), uint8_t(k)});
    }
  for (size_t i = 0; i < n; ++i) {
    SurfaceTriangle& t = s.triangles[i];
    if (!t.valid) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = welded[i][size_t(k)], b = welded[i][size_t((k + 1) % 3)];
      for (const auto& [j, ej] : edges[{std::min(a, b), std::max(a, b)}]) {
        if (j == i || !s.triangles[j].valid) continue;
        std::array<uint8_t, 2> v{};
        for (uint8_t m = 0; m < 3; ++m) {
          if (welded[j][m] == a) v[0] = m;
          if (welded[j][m] == b) v[1] = m;
        }
        t.next[size_t(k)] = int32_t(j);
        t.next_vertex[size_t(k)] = v;
        const SurfaceTriangle& u = s.triangles[j];
        t.seam[size_t(k)] = glm::length(u.px[v[0]] - t.px[size_t(k)]) > 1e-4 ||
                            glm::length(u.px[v[1]] - t.px[size_t((k + 1) % 3)]) > 1e-4;
        break;
      }
    }
  }
  s.cells = std::clamp(int(std::sqrt(double(n))), 1, 256);
  s.grid.resize(size_t(s.cells) * size_t(s.cells));
  for (size_t i = 0; i < n; ++i) {
    const SurfaceTriangle& t = s.triangles[i];
    if (!t.valid) continue;
    double x0 = t.px[0].x, x1 = x0, y0 = t.px[0].y, y1 = y0;
    for (const glm::dvec2& p : t.px) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    auto cell = [&](double v, int size) {
      return std::clamp(int(std::floor(v / size * s.cells)), 0, s.cells - 1);
    };
    for (int cy = cell(y0, height); cy <= cell(y1, height); ++cy)
      for (int cx = cell(x0, width); cx <= cell(x1, width); ++cx)
        s.grid[size_t(cy) * size_t(s.cells) + size_t(cx)].push_back(uint32_t(i));
  }
  return s;
}

int32_t locate_triangle(const ScratchSurface& s, glm::dvec2 px) {
  if (!(px.x >= 0 && px.x < s.width && px.y >= 0 && px.y < s.height)) return -1;
  const int cx = std::min(s.cells - 1, int(px.x / s.width * s.cells));
  const int cy = std::min(s.cells - 1, int(px.y / s.height * s.cells));
  for (uint32_t i : s.grid[size_t(cy) * size_t(s.cells) + size_t(cx)]) {
    const std::array<double, 3> b = barycentric(s.triangles[i], px);
    if (b[0] >= -1e-9 && b[1] >= -1e-9 && b[2] >= -1e-9) return int32_t(i);
  }
  return -1;
}

bool walk_surface(const ScratchSurface& s, SurfaceWalker& w, double length, std::vector<SeamCrossing>& out) {
  double remaining = length;
  // A bound on edges crossed in one step: a step is a few texels, so more is a walk stuck at a vertex.
  for (int crossed = 0; crossed < 256; ++crossed) {
    const SurfaceTriangle& t = s.triangles[size_t(w.tri)];
    const double g = world_per_pixel(t, w.heading);
    if (!(g > 0)) return false;
    const glm::dvec2 d = w.heading * (remaining / g);
    const std::array<double, 3> bp = barycentric(t, w.px), bq = barycentric(t, w.px + d);
    int leave = -1;  // the vertex opposite the edge the step leaves through first
    double tmin = 2;
    for (int i = 0; i < 3; ++i) {
      if (!(bq[size_t(i)] < 0)) continue;
      const double den = bp[size_t(i)] - bq[size_t(i)];
      const double at = den > 0 ? std::clamp(bp[size_t(i)] / den, 0.0, 1.0) : 0.0;
      if (at < tmin) tmin = at, leave = i;
    }
    if (leave < 0) {
      w.px += d;
      return true;
    }
    const int k = (leave + 1) % 3, k1 = (k + 1) % 3;  // the edge's vertices
    const glm::dvec2 x = w.px + tmin * d;
    const std::array<double, 3> bx = barycentric(t, x);
    const double sum = bx[size_t(k)] + bx[size_t(k1)];
    const double along = sum > 0 ? std::clamp(bx[size_t(k1)] / sum, 0.0, 1.0) : 0.5;
    remaining *= 1.0 - tmin;
    const int32_t next = t.next[size_t(k)];
    if (next < 0) {
      w.px = x;
      return false;
    }
    const SurfaceTriangle& u = s.triangles[size_t(next)];
    const auto [ia, ib] = t.next_vertex[size_t(k)];
    // Unfold the neighbour about the shared edge: a direction keeps its component along the edge and
    // its component across it (out of this triangle, into the next).
    const glm::dvec3 a = t.world[size_t(k)];
    const glm::dvec3 edge = glm::normalize(t.world[size_t(k1)] - a);
    const glm::dvec3 out_of = across(a - t.world[size_t(leave)], edge);
    const glm::dvec3 into = across(u.world[size_t(3 - ia - ib)] - a, edge);
    auto carry = [&](glm::dvec2 v) {
      const glm::dvec3 t3 = to_world(t, v);
      const glm::dvec2 p = to_pixels(u, glm::dot(t3, edge) * edge + glm::dot(t3, out_of) * into);
      const double len = glm::length(p);
      return len > 0 ? p / len : glm::dvec2(0.0);
    };
    w.heading = carry(w.heading);
    w.carried = carry(w.carried);
    const glm::dvec2 entry = (1.0 - along) * u.px[ia] + along * u.px[ib];
    if (t.seam[size_t(k)]) out.push_back({x, entry, w.tri, next});
    w.tri = next;
    w.px = entry;
    if (!(remaining > 0)) return true;
  }
  return false;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
