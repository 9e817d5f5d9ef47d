#pragma once
// Synthetic scenes for the proximity benchmarks: the thesis' pendulum set-up (a 226-vertex prism
// swinging over a plate, 256 frames), and random query points in a slab above a surface.
#include <sys/resource.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <random>
#include <vector>

#include "test_meshes.h"
#include "test_samples.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace bench {

// Plate 20 x 20 (20 x 20 cells, UV = unit square) at z = 0; a 1 x 1 x 4 prism subdivided 2 x 2 x 27
// (226 vertices, the thesis' figure 4.3 B) hangs from a pivot at z = 5 and swings about y with some
// jitter: its lower end passes 1.0 above the plate, so threshold 1.5 gives an arc of contacts.
inline std::shared_ptr<test::TestSamples> thesis_pendulum(size_t frames = 256, double fps = 24.0) {
  auto s = std::make_shared<test::TestSamples>();
  s->scratchee = test::grid_plate(20, 20, 20.f, 20.f, 0.f, {0, 0}, {1, 1}, -10.f, -10.f);
  s->set_times(frames, fps);
  const TriMesh prism = test::box_lattice(2, 2, 27, {-0.5f, -0.5f, -4.f}, {0.5f, 0.5f, 0.f});
  s->scratcher_tris = prism.triangles;
  const glm::dvec3 pivot(0, 0, 5);
  const double pi = 3.14159265358979323846, period = 64.0 / fps;
  for (size_t f = 0; f < frames; ++f) {
    const double t = s->time_list[f];
    const double th = 0.6 * std::sin(2 * pi * t / period) + 0.05 * std::sin(7.3 * t);
    const double om = 0.6 * 2 * pi / period * std::cos(2 * pi * t / period) + 0.05 * 7.3 * std::cos(7.3 * t);
    const glm::dmat4 rot = glm::rotate(glm::dmat4(1.0), th, glm::dvec3(0, 1, 0));
    std::vector<glm::vec3> p(prism.positions.size()), v(prism.positions.size());
    for (size_t i = 0; i < p.size(); ++i) {
      const glm::dvec3 r = glm::dvec3(rot * glm::dvec4(glm::dvec3(prism.positions[i]), 1.0));
      p[i] = glm::vec3(pivot + r);
      v[i] = glm::vec3(glm::cross(glm::dvec3(0, om, 0), r));
    }
    s->points.push_back(std::move(p));
    s->velocities.push_back(std::move(v));
  }
  return s;
}

// n points over the plate's extent [x0, x0 + size]^2, z in [0, 3].
inline std::vector<glm::vec3> slab_over_plate(size_t n, float x0, float size, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(x0, x0 + size), z(0.f, 3.f);
  std::vector<glm::vec3> p(n);
  for (auto& q : p) q = {xy(rng), xy(rng), z(rng)};
  return p;
}

// n points 0..3 above a sphere of radius r at the origin.
inline std::vector<glm::vec3> shell_over_sphere(size_t n, float r, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  std::uniform_real_distribution<float> h(0.f, 3.f);
  std::vector<glm::vec3> p(n);
  for (auto& q : p) {
    glm::vec3 d(g(rng), g(rng), g(rng));
    q = glm::normalize(d) * (r + h(rng));
  }
  return p;
}

inline double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

}  // namespace bench
TEXGRAPH_END_NAMESPACE  // namespace texgraph
