// builtin:pendulum against its documented geometry (builtin_pendulum.h), checked with brute force:
// the plate is the plane y = 0 over [-10, 10]^2, so a point's distance to it is its height.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/animation_eval.h"
#include "scene/builtin_pendulum.h"
#include "scene/lazy_samples.h"
#include "scene/scene_load.h"
#include "test_util.h"

using namespace texgraph::scene;

namespace {

std::shared_ptr<const LazySamples> pendulum_samples(int subdivisions, double noise, uint64_t seed = 0,
                                                    int64_t last = 256) {
  LoadOptions lo;
  lo.subdivisions = subdivisions;
  lo.noise_amplitude_deg = noise;
  lo.seed = seed;
  SampleSettings s;
  s.first_frame = 1;
  s.last_frame = last;
  return LazySamples::create(load_scene("builtin:pendulum", lo), s);
}

struct Contact {
  double angle_deg, radius_uv;
};

// Contacts within `threshold` of the plate, as angle (around the pivot, in UV) and radius.
std::vector<Contact> contacts(const LazySamples& s, double threshold) {
  const PendulumGeometry g;
  const glm::dvec2 c = g.pivot_uv();
  std::vector<Contact> out;
  std::vector<glm::vec3> P, V;
  for (size_t t = 0; t < s.times().size(); ++t) {
    s.scratcher_points(0, t, P, V);
    for (const auto& p : P) {
      if (std::abs(p.y) > threshold || std::abs(p.x) > 10 || std::abs(p.z) > 10) continue;
      const glm::dvec2 d = g.uv_of(p.x, p.z) - c;
      out.push_back({std::atan2(d.x, d.y) * 180 / M_PI, std::hypot(d.x, d.y)});
    }
  }
  return out;
}

// Empty 2-degree bins between the smallest and largest contact angle.
int empty_bins(const std::vector<Contact>& cs, double lo, double hi, double bin = 2.0) {
  std::vector<int> n(size_t(std::ceil((hi - lo) / bin)), 0);
  for (const auto& c : cs)
    if (c.angle_deg >= lo && c.angle_deg < hi) ++n[size_t((c.angle_deg - lo) / bin)];
  return int(std::count(n.begin(), n.end(), 0));
}

}  // namespace

TEST(Pendulum, ArmVertexCountsAndNames) {
  EXPECT_EQ(pendulum_arm_vertices(0), 8);
  EXPECT_EQ(pendulum_arm_vertices(27), 226);  // the thesis' subdivided prism
  for (int s : {0, 1, 27, 60}) {
    auto samples = pendulum_samples(s, 0, 0, 2);
    EXPECT_EQ(int64_t(samples->point_count(0)), pendulum_arm_vertices(s)) << s;
    EXPECT_EQ(samples->pair(0).scratcher, "arm");
    EXPECT_EQ(samples->pair(0).scratchee, "plate");
  }
}

TEST(Pendulum, PlateHasACleanUnitUvLayout) {
  auto samples = pendulum_samples(0, 0, 0, 1);
  const texgraph::TriMesh& plate = samples->scratchee_mesh(0);
  ASSERT_EQ(plate.uv_sets.size(), 1u);
  double area = 0;
  for (size_t v = 0; v < plate.positions.size(); ++v) {
    EXPECT_NEAR(plate.uv_sets[0][v].x, 0.5 + plate.positions[v].x / 20, 1e-6);
    EXPECT_NEAR(plate.uv_sets[0][v].y, 0.5 - plate.positions[v].z / 20, 1e-6);
  }
  for (const auto& t : plate.triangles) {  // UV triangles tile the unit square once, counter-clockwise
    const glm::vec2 a = plate.uv_sets[0][t.x], b = plate.uv_sets[0][t.y], c = plate.uv_sets[0][t.z];
    const double cross = double(b.x - a.x) * (c.y - a.y) - double(b.y - a.y) * (c.x - a.x);
    EXPECT_GT(cross, 0);
    area += cross / 2;
    const glm::vec3 n =
        glm::cross(plate.positions[t.y] - plate.positions[t.x], plate.positions[t.z] - plate.positions[t.x]);
    EXPECT_GT(n.y, 0);  // faces up
  }
  EXPECT_NEAR(area, 1.0, 1e-6);
  EXPECT_TRUE(samples->scratchee_rigid(0));
}

TEST(Pendulum, ArmEndFollowsTheDocumentedArc) {
  const PendulumGeometry g;
  auto samples = pendulum_samples(0, 0);
  const Scene& scene = samples->scene();
  const int arm = scene.find_node("arm");
  const double a = g.tilt_deg * M_PI / 180, L = g.arm_length;
  for (size_t t : {0u, 63u, 127u, 200u, 255u}) {
    const double f = samples->frames()[t];
    const double theta = -g.swing_amplitude_deg * M_PI / 180 * std::cos(2 * M_PI * f / g.swing_period_frames);
    // Pivot + R_y(theta) R_x(tilt) (0, -L, 0) = pivot + (-L sin a sin theta, -L cos a, -L sin a cos theta).
    const glm::dvec3 want = g.pivot() + glm::dvec3(-L * std::sin(a) * std::sin(theta), -L * std::cos(a),
                                                   -L * std::sin(a) * std::cos(theta));
    const glm::dvec3 end =
        glm::dvec3(world_transform(scene, uint32_t(arm), samples->times()[t]) * glm::dvec4(0, -L, 0, 1));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(end[c], want[c], 1e-6) << "frame " << f;
    EXPECT_NEAR(std::hypot(end.x - g.pivot_x, end.z - g.pivot_z), g.end_radius(), 1e-6);
  }
  // The arc lies well inside the plate's UV square.
  const glm::dvec2 c = g.pivot_uv();
  EXPECT_GT(c.y - g.end_radius_uv(), 0.0);
  EXPECT_LT(c.y + g.end_radius_uv(), 1.0);
  EXPECT_GT(c.x - g.end_radius_uv(), 0.0);
}

TEST(Pendulum, LowestVerticesGrazeThePlateThroughoutTheSwing) {
  const PendulumGeometry g;
  auto samples = pendulum_samples(27, 0);
  std::vector<glm::vec3> P, V;
  for (size_t t = 0; t < samples->times().size(); t += 5) {
    samples->scratcher_points(0, t, P, V);
    float lowest = 1e9f;
    for (const auto& p : P) lowest = std::min(lowest, p.y);
    EXPECT_NEAR(lowest, -g.penetration, 1e-5) << "frame " << samples->frames()[t];
  }
}

TEST(Pendulum, VelocitiesAreTheSwingsAngularVelocity) {
  // Noise off, the arm turns about the pivot's vertical axis: v = theta'(t) * (y x r), r from the pivot,
  // with theta' = A w sin(w f) * fps (w = 2 pi / period in frames).
  const PendulumGeometry g;
  auto samples = pendulum_samples(27, 0);
  std::vector<glm::vec3> P, V;
  for (size_t t : {10u, 100u, 128u, 250u}) {
    samples->scratcher_points(0, t, P, V);
    const double f = samples->frames()[t], w = 2 * M_PI / g.swing_period_frames;
    const double rate = g.swing_amplitude_deg * M_PI / 180 * w * std::sin(w * f) * g.fps;
    for (size_t i = 0; i < P.size(); ++i) {
      const glm::dvec3 r = glm::dvec3(P[i]) - g.pivot();
      const glm::dvec3 want = rate * glm::cross(glm::dvec3(0, 1, 0), r);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(V[i][c], want[c], 1e-3 + 1e-4 * glm::length(want));
    }
  }
}

TEST(Pendulum, NoNoiseMeansNoGapsAlongTheArc) {
  const PendulumGeometry g;
  for (int sub : {0, 27}) {
    const auto cs = contacts(*pendulum_samples(sub, 0), 1.5);
    ASSERT_GT(cs.size(), 256u);
    double lo = 1e9, hi = -1e9;
    for (const auto& c : cs) {
      lo = std::min(lo, c.angle_deg), hi = std::max(hi, c.angle_deg);
      // Every contact lies on the arm's lower end: between the inner edge and the outer bottom corner.
      EXPECT_GT(c.radius_uv, (g.contact_radius() - 1.2) / g.plate_size);
      EXPECT_LT(c.radius_uv, (g.end_radius() + g.arm_width) / g.plate_size);
    }
    EXPECT_GT(hi - lo, 2 * g.swing_amplitude_deg - 5) << "the arc spans the swing";
    EXPECT_EQ(empty_bins(cs, lo, hi), 0) << "subdivisions " << sub;
  }
}

TEST(Pendulum, NoiseLiftsTheEndLeavingGaps) {
  int with_gaps = 0;
  for (uint64_t seed : {0u, 1u, 2u, 3u}) {
    const auto clean = contacts(*pendulum_samples(27, 0, seed), 1.5);
    double lo = 1e9, hi = -1e9;
    for (const auto& c : clean) lo = std::min(lo, c.angle_deg), hi = std::max(hi, c.angle_deg);
    const auto noisy = contacts(*pendulum_samples(27, 30, seed), 1.5);
    const int gaps = empty_bins(noisy, lo, hi);
    with_gaps += gaps >= 2;
    // Skips, not a wipe-out: most of the arc is still scratched.
    EXPECT_LT(gaps, int((hi - lo) / 2 * 0.6)) << "seed " << seed;
    EXPECT_LT(noisy.size(), clean.size()) << "seed " << seed;
  }
  EXPECT_GE(with_gaps, 3) << "default noise should leave visible gaps for most seeds";
}

TEST(Pendulum, ThresholdsGiveSparseToDenseContacts) {
  auto samples = pendulum_samples(27, 30);
  const size_t n05 = contacts(*samples, 0.5).size(), n10 = contacts(*samples, 1.0).size(),
               n15 = contacts(*samples, 1.5).size(), n20 = contacts(*samples, 2.0).size();
  EXPECT_LT(n05, n10);
  EXPECT_LT(n10, n15);
  EXPECT_LT(n15, n20);
  EXPECT_LT(n05 * 2, n15) << "0.5 should be sparse next to 1.5";
}

TEST(Pendulum, DeterministicForASeed) {
  auto a = pendulum_samples(5, 30, 7), b = pendulum_samples(5, 30, 7), c = pendulum_samples(5, 30, 8);
  std::vector<glm::vec3> pa, va, pb, vb, pc, vc;
  bool differs = false;
  for (size_t t = 0; t < a->times().size(); t += 17) {
    a->scratcher_points(0, t, pa, va);
    b->scratcher_points(0, t, pb, vb);
    c->scratcher_points(0, t, pc, vc);
    EXPECT_EQ(pa, pb);
    EXPECT_EQ(va, vb);
    differs = differs || pa != pc;
  }
  EXPECT_TRUE(differs);
}
