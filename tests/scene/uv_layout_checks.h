#pragma once
// Independent checks of a generated UV layout, written from the definitions (not with the layout
// code): overlaps by rasterising texel centres, padding by conservative rasterisation, texel density
// per chart as sqrt(world area / UV area), and angle distortion triangle by triangle.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <vector>

#include "scene/uv_generate.h"

namespace uvtest {

struct LayoutReport {
  size_t triangles = 0, charts = 0;
  double min_signed_area = INFINITY;  // smallest UV signed area of a triangle (> 0: none flipped or flat)
  bool inside_unit_square = true;
  size_t overlap_texels = 0;     // texel centres inside two triangles' interiors (2048^2 grid)
  size_t padding_conflicts = 0;  // texels (diagonal <= padding) touched by two charts
  double density_spread = 0;     // max / min over charts of world size per UV unit
  double mean_angle_error = 0;   // degrees, area-weighted over triangles
  double max_angle_error = 0;    // degrees
  double used_fraction = 0;      // UV area covered by charts
};

inline double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

inline double angle_at(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {  // at a
  const glm::dvec3 u = b - a, v = c - a;
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}
inline double angle_at(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const glm::dvec2 u = b - a, v = c - a;
  return std::atan2(std::abs(cross2(u, v)), glm::dot(u, v));
}

// Closed triangle vs closed axis-aligned square [x0, x0 + s] x [y0, y0 + s], separating axes.
inline bool triangle_touches_square(const glm::dvec2 t[3], double x0, double y0, double s) {
  const glm::dvec2 box[4] = {{x0, y0}, {x0 + s, y0}, {x0 + s, y0 + s}, {x0, y0 + s}};
  for (int e = 0; e < 3; ++e) {
    const glm::dvec2 d = t[(e + 1) % 3] - t[e];
    const glm::dvec2 n(-d.y, d.x);
    double tlo = INFINITY, thi = -INFINITY, blo = INFINITY, bhi = -INFINITY;
    for (int k = 0; k < 3; ++k)
      tlo = std::min(tlo, glm::dot(n, t[k])), thi = std::max(thi, glm::dot(n, t[k]));
    for (auto& b : box) blo = std::min(blo, glm::dot(n, b)), bhi = std::max(bhi, glm::dot(n, b));
    if (thi < blo || bhi < tlo) return false;
  }
  return true;  // the x and y axes are covered by the caller's bounding-box loop
}

inline LayoutReport check_layout(const std::vector<glm::vec3>& positions,
                                 const texgraph::scene::GeneratedUvs& g, double padding) {
  LayoutReport r;
  r.triangles = g.triangles.size();
  r.charts = g.chart_count;
  for (const glm::vec2& p : g.uv)
    if (!(p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1)) r.inside_unit_square = false;

  std::vector<double> world(g.chart_count, 0), uv_area(g.chart_count, 0);
  double weight = 0;
  for (size_t t = 0; t < g.triangles.size(); ++t) {
    const glm::uvec3 tri = g.triangles[t];
    glm::dvec3 P[3];
    glm::dvec2 U[3];
    for (int k = 0; k < 3; ++k)
      P[k] = glm::dvec3(positions[g.source_vertex[tri[k]]]), U[k] = glm::dvec2(g.uv[tri[k]]);
    const double a3 = 0.5 * glm::length(glm::cross(P[1] - P[0], P[2] - P[0]));
    const double a2 = 0.5 * cross2(U[1] - U[0], U[2] - U[0]);
    r.min_signed_area = std::min(r.min_signed_area, a2);
    world[g.chart[t]] += a3;
    uv_area[g.chart[t]] += a2;
    r.used_fraction += a2;
    double err = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::abs(angle_at(P[k], P[(k + 1) % 3], P[(k + 2) % 3]) -
                                angle_at(U[k], U[(k + 1) % 3], U[(k + 2) % 3])) *
                       180 / M_PI;
      err += d / 3;
      r.max_angle_error = std::max(r.max_angle_error, d);
    }
    r.mean_angle_error += err * a3;
    weight += a3;
  }
  r.mean_angle_error /= weight;
  double lo = INFINITY, hi = 0;
  for (size_t c = 0; c < world.size(); ++c) {
    if (!(world[c] > 0)) continue;
    const double size_per_uv = std::sqrt(world[c] / uv_area[c]);
    lo = std::min(lo, size_per_uv), hi = std::max(hi, size_per_uv);
  }
  r.density_spread = hi / lo;

  // Overlaps: texel centres strictly inside a triangle, counted on a 2048 x 2048 grid.
  {
    const int R = 2048;
    std::vector<uint8_t> hits(size_t(R) * R, 0);
    for (const glm::uvec3& tri : g.triangles) {
      const glm::dvec2 a = glm::dvec2(g.uv[tri.x]) * double(R), b = glm::dvec2(g.uv[tri.y]) * double(R),
                       c = glm::dvec2(g.uv[tri.z]) * double(R);
      const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x})))),
                x1 = std::min(R - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
      const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y})))),
                y1 = std::min(R - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
      const double s = cross2(b - a, c - a) > 0 ? 1 : -1;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const glm::dvec2 p(x + 0.5, y + 0.5);
          if (s * cross2(b - a, p - a) > 0 && s * cross2(c - b, p - b) > 0 && s * cross2(a - c, p - c) > 0) {
            uint8_t& h = hits[size_t(y) * R + size_t(x)];
            if (h == 1) ++r.overlap_texels;
            h = uint8_t(std::min(2, h + 1));
          }
        }
    }
  }
  // Padding: with texels whose diagonal is at most the padding, two charts that keep the padding apart
  // never touch the same (closed) texel.
  if (padding > 0) {
    const int R = int(std::ceil(std::sqrt(2.0) / padding)) + 1;
    const double s = 1.0 / R;
    std::vector<int32_t> owner(size_t(R) * R, -1);
    std::vector<uint8_t> conflict(size_t(R) * R, 0);
    for (size_t t = 0; t < g.triangles.size(); ++t) {
      const glm::uvec3 tri = g.triangles[t];
      const glm::dvec2 T[3] = {glm::dvec2(g.uv[tri.x]), glm::dvec2(g.uv[tri.y]), glm::dvec2(g.uv[tri.z])};
      const int x0 = std::max(0, int(std::floor(std::min({T[0].x, T[1].x, T[2].x}) / s)) - 1),
                x1 = std::min(R - 1, int(std::floor(std::max({T[0].x, T[1].x, T[2].x}) / s)) + 1);
      const int y0 = std::max(0, int(std::floor(std::min({T[0].y, T[1].y, T[2].y}) / s)) - 1),
                y1 = std::min(R - 1, int(std::floor(std::max({T[0].y, T[1].y, T[2].y}) / s)) + 1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const double bx = x * s, by = y * s;
          if (std::max({T[0].x, T[1].x, T[2].x}) < bx || std::min({T[0].x, T[1].x, T[2].x}) > bx + s ||
              std::max({T[0].y, T[1].y, T[2].y}) < by || std::min({T[0].y, T[1].y, T[2].y}) > by + s ||
              !triangle_touches_square(T, bx, by, s))
            continue;
          int32_t& o = owner[size_t(y) * R + size_t(x)];
          if (o < 0) {
            o = int32_t(g.chart[t]);
          } else if (o != int32_t(g.chart[t]) && !conflict[size_t(y) * R + size_t(x)]) {
            conflict[size_t(y) * R + size_t(x)] = 1;
            ++r.padding_conflicts;
          }
        }
    }
  }
  return r;
}

}  // namespace uvtest
