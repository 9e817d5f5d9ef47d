#pragma once
// Closed, welded, UV-less test surfaces for the automatic UV layout (tests, benchmark, preview tool):
// each is one vertex per surface point, triangles counter-clockwise seen from outside.
#include <cmath>
#include <glm/vec3.hpp>
#include <vector>

namespace uvtest {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};

// Grid surface through `at` (u, v in [0, 1]), nu x nv quads, closed in u (and in v with `wrap_v`)
// by index wrap-around; `pole_v0` / `pole_v1` collapse the v = 0 / v = 1 rows into one vertex each.
template <class F>
Mesh grid_surface(int nu, int nv, bool wrap_u, bool pole_v0, bool pole_v1, F at, bool wrap_v = false) {
  Mesh m;
  const int cols = wrap_u ? nu : nu + 1;
  std::vector<std::vector<unsigned>> id(size_t(nv + 1), std::vector<unsigned>(size_t(cols)));
  for (int j = 0; j <= nv; ++j) {
    if (wrap_v && j == nv) {
      id[size_t(j)] = id[0];
      continue;
    }
    const bool pole = (j == 0 && pole_v0) || (j == nv && pole_v1);
    for (int i = 0; i < cols; ++i) {
      if (pole && i > 0) {
        id[size_t(j)][size_t(i)] = id[size_t(j)][0];
        continue;
      }
      id[size_t(j)][size_t(i)] = unsigned(m.positions.size());
      m.positions.push_back(at(double(i) / nu, double(j) / nv));
    }
  }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const unsigned a = id[size_t(j)][size_t(i)], b = id[size_t(j)][size_t((i + 1) % cols)];
      const unsigned c = id[size_t(j + 1)][size_t((i + 1) % cols)], d = id[size_t(j + 1)][size_t(i)];
      if (a != b && b != c) m.triangles.emplace_back(a, b, c);
      if (a != c && c != d) m.triangles.emplace_back(a, c, d);
    }
  return m;
}

// Appends `b` to `a`, welding nothing (callers share exact positions so the layout's weld joins them).
inline void append(Mesh& a, const Mesh& b) {
  const unsigned base = unsigned(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) a.triangles.push_back(t + glm::uvec3(base));
}

// Unit cube [-1, 1]^3, n x n quads a face.
inline Mesh cube(int n) {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2)
      append(m, grid_surface(n, n, false, false, false, [&](double u, double v) {
               glm::vec3 p;
               // (u, v) -> face point; the two in-plane axes ordered so the normal points outward.
               const int a1 = (axis + (side > 0 ? 1 : 2)) % 3, a2 = (axis + (side > 0 ? 2 : 1)) % 3;
               p[axis] = float(side);
               p[a1] = float(2 * u - 1);
               p[a2] = float(2 * v - 1);
               return p;
             }));
  return m;
}

// Closed cylinder around +Y: radius 1, height 2, `around` segments, caps as rings down to the centre.
inline Mesh cylinder(int around, int along, int rings) {
  Mesh m = grid_surface(around, along, true, false, false, [&](double u, double v) {
    const double a = 2 * M_PI * u;
    return glm::vec3(float(std::cos(a)), float(2 * v - 1), float(-std::sin(a)));
  });
  for (int cap = 0; cap < 2; ++cap)
    append(m, grid_surface(around, rings, true, false, true, [&](double u, double v) {
             const double a = 2 * M_PI * (cap ? u : -u), r = 1 - v;
             return glm::vec3(float(r * std::cos(a)), cap ? 1.f : -1.f, float(-r * std::sin(a)));
           }));
  return m;
}

inline Mesh sphere(int around, int along) {
  return grid_surface(around, along, true, true, true, [](double u, double v) {
    const double a = 2 * M_PI * u, b = M_PI * (v - 0.5);
    return glm::vec3(float(std::cos(b) * std::cos(a)), float(std::sin(b)), float(-std::cos(b) * std::sin(a)));
  });
}

// Torus around +Y: ring radius 1, tube radius 0.35.
inline Mesh torus(int around, int tube) {
  return grid_surface(
      around, tube, true, false, false,
      [](double u, double v) {
        const double a = 2 * M_PI * u, b = 2 * M_PI * v;
        const double r = 1 + 0.35 * std::cos(b);
        return glm::vec3(float(r * std::cos(a)), float(0.35 * std::sin(b)), float(-r * std::sin(a)));
      },
      true);
}

// A spur gear with a bore: `teeth` trapezoid teeth (sharp flanks) with rounded tips, faces as radial
// rings from the bore to the tooth outline, height 0.4. About 2 * samples * (2 rings + 2 layers) triangles.
inline Mesh gear(int teeth, int samples_per_tooth, int rings, int layers) {
  const int n = teeth * samples_per_tooth;
  auto outline = [&](double u) {  // radius at angle fraction u
    const double s = std::fmod(u * teeth, 1.0);
    if (s < 0.35) return 1.0;                                             // root
    if (s < 0.45) return 1.0 + 0.2 * (s - 0.35) / 0.1;                    // flank
    if (s < 0.85) return 1.2 + 0.03 * std::sin(M_PI * (s - 0.45) / 0.4);  // rounded tip
    if (s < 0.95) return 1.2 - 0.2 * (s - 0.85) / 0.1;                    // flank
    return 1.0;
  };
  const double bore = 0.4, h = 0.2;
  auto ring_point = [&](double u, double t, double y) {
    const double a = 2 * M_PI * u, r = bore + (outline(u) - bore) * t;
    return glm::vec3(float(r * std::cos(a)), float(y), float(-r * std::sin(a)));
  };
  Mesh m;
  // Outer wall (normal out), bore wall (normal in), top face (+Y), bottom face (-Y).
  append(m, grid_surface(n, layers, true, false, false,
                         [&](double u, double v) { return ring_point(u, 1, -h + 2 * h * v); }));
  append(m, grid_surface(n, layers, true, false, false,
                         [&](double u, double v) { return ring_point(1 - u, 0, -h + 2 * h * v); }));
  append(m, grid_surface(n, rings, true, false, false,
                         [&](double u, double v) { return ring_point(u, 1 - v, h); }));
  append(m, grid_surface(n, rings, true, false, false,
                         [&](double u, double v) { return ring_point(1 - u, 1 - v, -h); }));
  return m;
}

}  // namespace uvtest
