#pragma once
// Meshes for proximity tests and benchmarks, and an independent brute-force closest point
// (double precision, projection onto the plane then clamping to the edges) to check against.
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <random>
#include <vector>

#include "texgraph/domain/samples.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace test {

// nx x ny cells over [x0, x0 + sx] x [y0, y0 + sy] at height z, normal +z, UV = the unit square
// mapped over the plate (or over `uv0`..`uv1`).
inline TriMesh grid_plate(int nx, int ny, float sx, float sy, float z = 0.f, glm::vec2 uv0 = {0, 0},
                          glm::vec2 uv1 = {1, 1}, float x0 = 0.f, float y0 = 0.f) {
  TriMesh m;
  m.uv_sets.resize(1);
  m.uv_set_names = {"map1"};
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const float fu = float(i) / float(nx), fv = float(j) / float(ny);
      m.positions.push_back({x0 + fu * sx, y0 + fv * sy, z});
      m.normals.push_back({0, 0, 1});
      m.uv_sets[0].push_back(uv0 + glm::vec2(fu, fv) * (uv1 - uv0));
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = uint32_t(j * (nx + 1) + i), b = a + 1, c = a + uint32_t(nx + 1), d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

// Appends b to a (indices offset).
inline void append_mesh(TriMesh& a, const TriMesh& b) {
  const uint32_t base = uint32_t(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  if (a.uv_sets.empty()) a.uv_sets.resize(1), a.uv_set_names = {"map1"};
  a.uv_sets[0].insert(a.uv_sets[0].end(), b.uv_sets[0].begin(), b.uv_sets[0].end());
  for (auto t : b.triangles) a.triangles.push_back(t + glm::uvec3(base));
}

// A thin plate: top face z = +h/2 (normal +z, UVs u in [0, 0.5]) and bottom face z = -h/2 (normal
// -z, UVs u in [0.5, 1]) over [0, s] x [0, s]. The UV's u tells which face a contact is on.
inline TriMesh thin_plate(int n, float s, float h) {
  TriMesh top = grid_plate(n, n, s, s, h / 2, {0, 0}, {0.5f, 1});
  TriMesh bottom = grid_plate(n, n, s, s, -h / 2, {0.5f, 0}, {1, 1});
  for (auto& t : bottom.triangles) std::swap(t.y, t.z);  // wind downwards
  for (auto& nrm : bottom.normals) nrm = {0, 0, -1};
  append_mesh(top, bottom);
  return top;
}

// A UV sphere of radius r (2 * rings * segments triangles, poles included), UV = (lon, lat).
inline TriMesh uv_sphere(int rings, int segments, float r, glm::vec3 centre = {0, 0, 0}) {
  TriMesh m;
  m.uv_sets.resize(1);
  m.uv_set_names = {"map1"};
  const double pi = 3.14159265358979323846;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i <= segments; ++i) {
      const double th = pi * j / rings, ph = 2 * pi * i / segments;
      const glm::vec3 n(float(std::sin(th) * std::cos(ph)), float(std::sin(th) * std::sin(ph)),
                        float(std::cos(th)));
      m.positions.push_back(centre + r * n);
      m.normals.push_back(n);
      m.uv_sets[0].push_back({float(i) / segments, 1.f - float(j) / rings});
    }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = uint32_t(j * (segments + 1) + i), b = a + 1, c = a + uint32_t(segments + 1),
                     d = c + 1;
      m.triangles.push_back({a, c, d});
      m.triangles.push_back({a, d, b});
    }
  return m;
}

// The surface of an axis-aligned box [lo, hi] subdivided into nx x ny x nz cells, vertices shared
// (welded on the lattice): 2 x 2 x 27 gives the thesis' 226-vertex prism. Outward winding.
inline TriMesh box_lattice(int nx, int ny, int nz, glm::vec3 lo, glm::vec3 hi) {
  TriMesh m;
  m.uv_sets.resize(1);
  const int n[3] = {nx, ny, nz};
  std::vector<int32_t> index(size_t((nx + 1) * (ny + 1) * (nz + 1)), -1);
  auto vertex = [&](int i, int j, int k) {
    int32_t& id = index[size_t((k * (ny + 1) + j) * (nx + 1) + i)];
    if (id < 0) {
      id = int32_t(m.positions.size());
      const glm::vec3 f(float(i) / float(nx), float(j) / float(ny), float(k) / float(nz));
      m.positions.push_back(lo + f * (hi - lo));
      m.uv_sets[0].push_back({f.x, f.y});
    }
    return uint32_t(id);
  };
  // Each face: axis a fixed at 0 or n[a]; the other two axes (u, v) run over the face's grid.
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      for (int i = 0; i < n[u]; ++i)
        for (int j = 0; j < n[v]; ++j) {
          auto at = [&](int di, int dj) {
            int c[3];
            c[a] = side ? n[a] : 0, c[u] = i + di, c[v] = j + dj;
            return vertex(c[0], c[1], c[2]);
          };
          const uint32_t p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          // (u, v, a) is right-handed, so u x v points along +a: wind (u, v) for the far side.
          if (side) {
            m.triangles.push_back({p00, p10, p11});
            m.triangles.push_back({p00, p11, p01});
          } else {
            m.triangles.push_back({p00, p11, p10});
            m.triangles.push_back({p00, p01, p11});
          }
        }
    }
  return m;
}

// n unconnected random triangles in [-s, s]^3 with random UVs.
inline TriMesh random_soup(int n, float s, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-s, s), uv(0.f, 1.f), off(-1.f, 1.f);
  TriMesh m;
  m.uv_sets.resize(1);
  for (int t = 0; t < n; ++t) {
    const glm::vec3 c(pos(rng), pos(rng), pos(rng));
    for (int k = 0; k < 3; ++k) {
      m.positions.push_back(c + glm::vec3(off(rng), off(rng), off(rng)));
      m.uv_sets[0].push_back({uv(rng), uv(rng)});
    }
    m.triangles.push_back(glm::uvec3(uint32_t(3 * t), uint32_t(3 * t + 1), uint32_t(3 * t + 2)));
  }
  return m;
}

// A bumpy connected surface: a grid with random heights, continuous UVs.
inline TriMesh random_terrain(int n, float s, float bump, uint32_t seed) {
  TriMesh m = grid_plate(n, n, s, s, 0.f, {0, 0}, {1, 1}, -s / 2, -s / 2);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> h(-bump, bump);
  for (auto& p : m.positions) p.z = h(rng);
  m.normals.clear();
  return m;
}

struct RefHit {
  double distance = std::numeric_limits<double>::infinity();
  uint32_t triangle = 0;
  glm::dvec3 point{0.0};
  glm::dvec2 uv{0.0};
};

// Independent point-triangle closest point: orthogonal projection onto the plane; if it falls
// outside the triangle the answer is on the boundary, so take the best clamped edge projection.
inline void ref_closest(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                        glm::dvec3& q, glm::dvec3& w) {
  q = a, w = {1.0, 0.0, 0.0};
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  if (n2 > 0) {
    const glm::dvec3 x = p - glm::dot(p - a, n) / n2 * n;
    const double wa = glm::dot(glm::cross(b - x, c - x), n) / n2,
                 wb = glm::dot(glm::cross(c - x, a - x), n) / n2;
    const double wc = 1.0 - wa - wb;
    if (wa >= 0 && wb >= 0 && wc >= 0) {
      q = x, w = {wa, wb, wc};
      return;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  const glm::dvec3 v[3] = {a, b, c};
  for (int e = 0; e < 3; ++e) {
    const glm::dvec3 s0 = v[e], s1 = v[(e + 1) % 3], d = s1 - s0;
    const double len2 = glm::dot(d, d);
    double t = len2 > 0 ? glm::dot(p - s0, d) / len2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    const glm::dvec3 y = s0 + t * d;
    const double dist = glm::length(p - y);
    if (dist < best) {
      best = dist, q = y;
      glm::dvec3 ww(0.0);
      ww[e] = 1 - t, ww[(e + 1) % 3] = t;
      w = ww;
    }
  }
}

// Closest point over all triangles of `positions` (world) with UVs from `uv`.
inline RefHit brute_force(const glm::dvec3& p, const std::vector<glm::vec3>& positions,
                          const std::vector<glm::uvec3>& tris, const std::vector<glm::vec2>& uv) {
  RefHit best;
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const glm::uvec3 i = tris[t];
    glm::dvec3 q(0.0), w(0.0);
    ref_closest(p, glm::dvec3(positions[i.x]), glm::dvec3(positions[i.y]), glm::dvec3(positions[i.z]), q, w);
    const double d = glm::length(p - q);
    if (d < best.distance) {
      best.distance = d, best.triangle = t, best.point = q;
      best.uv = w.x * glm::dvec2(uv[i.x]) + w.y * glm::dvec2(uv[i.y]) + w.z * glm::dvec2(uv[i.z]);
    }
  }
  return best;
}

// Every triangle whose distance is within `slack` of the best, with its UV: the acceptable answers.
inline std::vector<RefHit> near_ties(const glm::dvec3& p, const std::vector<glm::vec3>& positions,
                                     const std::vector<glm::uvec3>& tris, const std::vector<glm::vec2>& uv,
                                     double best, double slack) {
  std::vector<RefHit> out;
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const glm::uvec3 i = tris[t];
    glm::dvec3 q(0.0), w(0.0);
    ref_closest(p, glm::dvec3(positions[i.x]), glm::dvec3(positions[i.y]), glm::dvec3(positions[i.z]), q, w);
    const double d = glm::length(p - q);
    if (d <= best + slack)
      out.push_back(
          {d, t, q, w.x * glm::dvec2(uv[i.x]) + w.y * glm::dvec2(uv[i.y]) + w.z * glm::dvec2(uv[i.z])});
  }
  return out;
}

}  // namespace test
TEXGRAPH_END_NAMESPACE  // namespace texgraph
