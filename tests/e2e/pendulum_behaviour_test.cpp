// What the thesis reports about its pendulum test (section 4), checked on our default graph: the map is
// an arc of the radius the geometry gives; noise leaves voids; more threshold or more frames never
// means fewer contacts; an 8-vertex prism sampled at its vertices marks only thin lines where its
// edges pass, while surface sampling covers the full width.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

#include "e2e_support.h"
#include "scene/builtin_pendulum.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace e2e {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Circle {
  double cx, cy, r, rms;
};

// Geometric least-squares circle (minimise sum (|p - c| - r)^2) by Gauss-Newton from the centroid. An
// algebraic (Kasa) fit is biased towards small radii on a thick partial arc, which is what the map is.
Circle fit_circle(const std::vector<glm::dvec2>& p) {
  glm::dvec2 c(0);
  for (auto& q : p) c += q;
  c /= double(p.size());
  c.y -= 0.1;  // start below the arc's centroid, on the concave side
  double r = 0;
  for (int iter = 0; iter < 50; ++iter) {
    r = 0;
    for (auto& q : p) r += glm::length(q - c);
    r /= double(p.size());
    // With r eliminated, the Gauss-Newton step for c solves (J^T J) dc = -J^T e, J_i = -(q_i - c)/|q_i - c| +
    // mean.
    glm::dvec2 mean_u(0);
    for (auto& q : p) mean_u += (q - c) / glm::length(q - c);
    mean_u /= double(p.size());
    double a = 0, b = 0, d = 0, g0 = 0, g1 = 0;
    for (auto& q : p) {
      double len = glm::length(q - c);
      glm::dvec2 j = -(q - c) / len + mean_u;
      double e = len - r;
      a += j.x * j.x, b += j.x * j.y, d += j.y * j.y, g0 += j.x * e, g1 += j.y * e;
    }
    double det = a * d - b * b;
    if (std::fabs(det) < 1e-300) break;
    glm::dvec2 step(-(d * g0 - b * g1) / det, -(a * g1 - b * g0) / det);
    c += step;
    if (glm::length(step) < 1e-12) break;
  }
  double sq = 0;
  for (auto& q : p) {
    double e = glm::length(q - c) - r;
    sq += e * e;
  }
  return {c.x, c.y, r, std::sqrt(sq / double(p.size()))};
}

std::vector<glm::dvec2> uvs(const Contacts& c) {
  std::vector<glm::dvec2> out;
  for (auto& u : c.uv) out.emplace_back(u.x, u.y);
  return out;
}

// Fraction of empty bins between the first and last occupied one.
double empty_fraction(const std::vector<double>& values, double bin) {
  if (values.empty()) return 1;
  double lo = *std::min_element(values.begin(), values.end()),
         hi = *std::max_element(values.begin(), values.end());
  size_t n = size_t((hi - lo) / bin) + 1;
  std::vector<int> count(n, 0);
  for (double v : values) count[std::min(n - 1, size_t((v - lo) / bin))]++;
  return double(std::count(count.begin(), count.end(), 0)) / double(n);
}

const scene::PendulumGeometry kGeom;

TEST(PendulumMap, IsAnArcOfTheGeometrysRadius) {
  Evaluator ev(memory_only());
  auto c = contacts_of(ev, {{"scene.noise_amplitude", 0.0}, {"sampling", "surface"}});
  ASSERT_TRUE(c);
  ASSERT_GT(c->size(), 1000u);
  Circle fit = fit_circle(uvs(*c));
  // Centre: the pivot's UV, hand-derived from the set-up: u = 0.5 + x / 20, v = 0.5 - z / 20 -> (0.5, 0.3).
  EXPECT_NEAR(fit.cx, 0.5, 0.01);
  EXPECT_NEAR(fit.cy, 0.3, 0.01);
  // Radius, hand-derived from the set-up: the arm hangs at `tilt` from vertical, so a point of it at height
  // h above its lowest edge is h tan(tilt) nearer the pivot's axis. That edge is `penetration` below the
  // plate, so contacts (up to `threshold` above the plate) span from the lowest edge's radius minus
  // (threshold + penetration) tan(tilt) out to the lower end's outer edge.
  const double t = 1.5, tilt = kGeom.tilt_deg * kPi / 180;
  double inner = (kGeom.contact_radius() - (t + kGeom.penetration) * std::tan(tilt)) / kGeom.plate_size;
  double outer = (kGeom.end_radius() + 0.5 * kGeom.arm_width * std::cos(tilt)) / kGeom.plate_size;
  EXPECT_GT(fit.r, inner);
  EXPECT_LT(fit.r, outer);
  // Every contact lies in that annulus around the pivot's UV (0.5, 0.3), within half a texel of 1024.
  for (auto& u : c->uv) {
    double d = std::hypot(u.x - 0.5, u.y - 0.3);
    ASSERT_GT(d, inner - 0.0005) << u.x << "," << u.y;
    ASSERT_LT(d, outer + 0.0005) << u.x << "," << u.y;
  }
  // An arc, not a blob: contacts hug the circle within the arm's width.
  EXPECT_LT(fit.rms, kGeom.arm_width / kGeom.plate_size);
}

std::vector<double> angles_around_pivot(const Contacts& c) {
  std::vector<double> a;
  for (auto& u : c.uv) a.push_back(std::atan2(u.y - 0.3, u.x - 0.5) * 180 / kPi);
  return a;
}

TEST(PendulumMap, NoiseLeavesVoidsAlongTheArc) {
  Evaluator ev(memory_only());
  auto calm = contacts_of(ev, {{"scene.noise_amplitude", 0.0}});
  auto noisy = contacts_of(ev, {{"scene.noise_amplitude", 45.0}});
  ASSERT_TRUE(calm && noisy);
  double calm_gaps = empty_fraction(angles_around_pivot(*calm), 1.0);
  double noisy_gaps = empty_fraction(angles_around_pivot(*noisy), 1.0);
  EXPECT_EQ(calm_gaps, 0.0) << "without noise the end grazes the plate along the whole arc";
  EXPECT_GT(noisy_gaps, 0.05) << "noise lifts the end off the plate: the arc must have gaps";
  EXPECT_LT(noisy->size(), calm->size());
}

TEST(PendulumMap, ContactsNeverFallAsThresholdOrFramesGrow) {
  Evaluator ev(memory_only());
  size_t last = 0;
  // The proximity threshold only: the graph's "threshold" also spaces the surface points by it, and
  // fewer points may make fewer contacts.
  for (double t : {0.5, 1.0, 1.5, 2.0}) {
    size_t n = contacts_of(ev, {{"contacts.threshold", t}})->size();
    EXPECT_GE(n, last) << "threshold " << t;
    last = n;
  }
  EXPECT_GT(last, 0u);
  last = 0;
  for (int f : {64, 128, 192, 256}) {
    size_t n = contacts_of(ev, {{"frames", ParamValue::array({1, f})}})->size();
    EXPECT_GE(n, last) << "frames 1.." << f;
    last = n;
  }
}

std::vector<double> radii_around_pivot(const Contacts& c) {
  std::vector<double> r;
  for (auto& u : c.uv) r.push_back(std::hypot(u.x - 0.5, u.y - 0.3));
  return r;
}

TEST(PendulumMap, VertexSamplingMarksEdgesSurfaceSamplingCoversTheWidth) {
  Evaluator ev(memory_only());
  Settings base = {{"scene.noise_amplitude", 0.0}, {"scene.subdivisions", 0}};
  auto with = [&](const char* sampling) {
    Settings s = base;
    s.push_back({"sampling", sampling});
    return contacts_of(ev, s);
  };
  auto vertices = with("vertices"), surface = with("surface");
  ASSERT_TRUE(vertices && surface);
  ASSERT_GT(vertices->size(), 0u);
  // Radial profile across the arc in bins of a tenth of the arm's width: an 8-vertex prism's lower end has
  // vertices only at its edges, so most bins between them are empty; surface points fill them.
  double bin = kGeom.arm_width / kGeom.plate_size / 10;
  double v_empty = empty_fraction(radii_around_pivot(*vertices), bin);
  double s_empty = empty_fraction(radii_around_pivot(*surface), bin);
  EXPECT_GT(v_empty, 0.5) << "vertex sampling should leave the width between edges empty";
  EXPECT_LT(s_empty, 0.1) << "surface sampling should cover the full width";
}

}  // namespace
}  // namespace e2e
TEXGRAPH_END_NAMESPACE  // namespace texgraph
