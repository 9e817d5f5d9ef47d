#include "scene/primitives.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <tuple>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

void compute_normals(SceneMesh& m) {
  std::vector<glm::dvec3> acc(m.positions.size(), glm::dvec3(0.0));
  for (const auto& t : m.triangles) {
    const glm::dvec3 a(m.positions[t.x]), b(m.positions[t.y]), c(m.positions[t.z]);
    const glm::dvec3 n = glm::cross(b - a, c - a);  // length = 2 * area: area-weighted
    acc[t.x] += n, acc[t.y] += n, acc[t.z] += n;
  }
  m.normals.resize(m.positions.size());
  for (size_t i = 0; i < acc.size(); ++i) {
    const double len = glm::length(acc[i]);
    m.normals[i] = len > 0 ? glm::vec3(acc[i] / len) : glm::vec3(0, 1, 0);
  }
}

SceneMesh make_plate(const std::string& name, double size, int n) {
  SceneMesh m;
  m.name = name;
  m.uv_sets.resize(1);
  m.uv_set_names = {"map1"};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -size / 2 + size * i / n, z = -size / 2 + size * j / n;
      m.positions.emplace_back(float(x), 0.f, float(z));
      m.normals.emplace_back(0.f, 1.f, 0.f);
      m.uv_sets[0].emplace_back(float(0.5 + x / size), float(0.5 - z / size));
    }
  auto id = [n](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      // (x0,z0), (x0,z1), (x1,z0) is counter-clockwise seen from +Y.
      m.triangles.emplace_back(id(i, j), id(i, j + 1), id(i + 1, j));
      m.triangles.emplace_back(id(i + 1, j), id(i, j + 1), id(i + 1, j + 1));
    }
  return m;
}

SceneMesh make_box_grid(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, int nx, int ny, int nz) {
  SceneMesh m;
  m.name = name;
  const int n[3] = {nx, ny, nz};
  std::map<std::tuple<int, int, int>, uint32_t> index;
  auto vertex = [&](int i, int j, int k) {
    auto key = std::make_tuple(i, j, k);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const glm::dvec3 p(lo.x + (hi.x - lo.x) * i / nx, lo.y + (hi.y - lo.y) * j / ny,
                       lo.z + (hi.z - lo.z) * k / nz);
    const uint32_t id = uint32_t(m.positions.size());
    m.positions.emplace_back(p);
    index.emplace(key, id);
    return id;
  };
  // Lattice order first, so vertex ids do not depend on the face loop below.
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        if (i == 0 || i == nx || j == 0 || j == ny || k == 0 || k == nz) vertex(i, j, k);
  const glm::dvec3 centre = (lo + hi) * 0.5;
  // Each side: fixed axis `a` at lattice 0 or n[a]; the grid spans the other two axes b, c.
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int side = 0; side < 2; ++side)
      for (int u = 0; u < n[b]; ++u)
        for (int v = 0; v < n[c]; ++v) {
          auto at = [&](int du, int dv) {
            int l[3];
            l[a] = side ? n[a] : 0;
            l[b] = u + du;
            l[c] = v + dv;
            return vertex(l[0], l[1], l[2]);
          };
          uint32_t q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
          const glm::dvec3 p0(m.positions[q[0]]), p1(m.positions[q[1]]), p2(m.positions[q[2]]);
          const glm::dvec3 normal = glm::cross(p1 - p0, p2 - p0);
          if (glm::dot(normal, p0 - centre) < 0) std::swap(q[1], q[3]);  // face outward
          m.triangles.emplace_back(q[0], q[1], q[2]);
          m.triangles.emplace_back(q[0], q[2], q[3]);
        }
  }
  compute_normals(m);
  return m;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph

    TEXGRAPH_BEGIN_NAMESPACE namespace scene {
  SceneMesh make_cylinder(const std::string& name, double r, double y0, double y1, int around, int along) {
    SceneMesh m;
    m.name = name;
    m.uv_sets.resize(1);
    m.uv_set_names = {"map1"};
    for (int j = 0; j <= along; ++j)
      for (int i = 0; i <= around; ++i) {
        const double a = 2 * std::numbers::pi * i / around, y = y0 + (y1 - y0) * j / along;
        // angle a from +X toward -Z: (cos a, -sin a) in (x, z)
        m.positions.emplace_back(float(r * std::cos(a)), float(y), float(-r * std::sin(a)));
        m.normals.emplace_back(float(std::cos(a)), 0.f, float(-std::sin(a)));
        m.uv_sets[0].emplace_back(float(double(i) / around), float(double(j) / along));
      }
    auto id = [around](int i, int j) { return uint32_t(j * (around + 1) + i); };
    for (int j = 0; j < along; ++j)
      for (int i = 0; i < around; ++i) {
        // Counter-clockwise seen from outside: (i, j), (i+1, j), (i+1, j+1).
        m.triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        m.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
      }
    return m;
  }

  SceneMesh make_uv_box(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, int along) {
    SceneMesh m;
    m.name = name;
    m.uv_sets.resize(1);
    m.uv_set_names = {"map1"};
    const double margin = 0.02;
    int island = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side, ++island) {
        const int b = (axis + 1) % 3, c = (axis + 2) % 3;
        const int nb = b == 1 ? along : 1, nc = c == 1 ? along : 1;
        const glm::dvec2 origin(double(island % 3) / 3, double(island / 3) / 2);
        const uint32_t base = uint32_t(m.positions.size());
        for (int v = 0; v <= nc; ++v)
          for (int u = 0; u <= nb; ++u) {
            glm::dvec3 p;
            p[axis] = side ? hi[axis] : lo[axis];
            // b x c = +axis: on the -axis side run b backwards so the face (and its UVs) stay
            // counter-clockwise seen from outside, without mirrored islands.
            p[b] = side ? lo[b] + (hi[b] - lo[b]) * u / nb : hi[b] - (hi[b] - lo[b]) * u / nb;
            p[c] = lo[c] + (hi[c] - lo[c]) * v / nc;
            m.positions.emplace_back(p);
            m.uv_sets[0].emplace_back(float(origin.x + margin + (1.0 / 3 - 2 * margin) * u / nb),
                                      float(origin.y + margin + (0.5 - 2 * margin) * v / nc));
          }
        for (int v = 0; v < nc; ++v)
          for (int u = 0; u < nb; ++u) {
            uint32_t q[4] = {base + uint32_t(v * (nb + 1) + u), base + uint32_t(v * (nb + 1) + u + 1),
                             base + uint32_t((v + 1) * (nb + 1) + u + 1),
                             base + uint32_t((v + 1) * (nb + 1) + u)};
            m.triangles.emplace_back(q[0], q[1], q[2]);
            m.triangles.emplace_back(q[0], q[2], q[3]);
          }
      }
    compute_normals(m);  // per face: the faces do not share vertices
    return m;
  }

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
