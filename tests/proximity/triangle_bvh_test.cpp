// TriangleBvh (Embree rtcPointQuery) against brute force over every triangle.
#include "proximity/triangle_bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "proximity/closest_point.h"
#include "test_meshes.h"

using namespace texgraph;
using proximity::ClosestHit;
using proximity::TriangleBvh;

namespace {

// Checks one query: found iff within radius (points within 1e-5 of the bound are not judged), and
// the hit is one of the reference's (near-)closest triangles with the same distance and UV.
void check_query(const TriangleBvh& bvh, const TriMesh& m, const glm::vec3& p, float radius) {
  const auto ref = test::brute_force(glm::dvec3(p), m.positions, m.triangles, m.uv_sets[0]);
  ClosestHit h;
  const bool found = bvh.closest(p, radius, h);
  const bool ref_found = ref.distance <= radius;
  if (std::abs(ref.distance - radius) < 1e-5) return;
  ASSERT_EQ(found && std::sqrt(h.distance2) <= radius, ref_found) << "d=" << ref.distance;
  if (!ref_found) return;
  ASSERT_NEAR(std::sqrt(double(h.distance2)), ref.distance, 1e-5);
  const auto ties =
      test::near_ties(glm::dvec3(p), m.positions, m.triangles, m.uv_sets[0], ref.distance, 1e-5);
  bool matched = false;
  for (const auto& t : ties) {
    if (t.triangle != h.triangle) continue;
    const glm::uvec3 i = m.triangles[h.triangle];
    const auto& uv = m.uv_sets[0];
    const glm::vec2 huv = (1.f - h.b1 - h.b2) * uv[i.x] + h.b1 * uv[i.y] + h.b2 * uv[i.z];
    EXPECT_NEAR(huv.x, t.uv.x, 1e-5);
    EXPECT_NEAR(huv.y, t.uv.y, 1e-5);
    EXPECT_LT(glm::length(glm::dvec3(h.point) - t.point), 1e-5);
    matched = true;
  }
  ASSERT_TRUE(matched) << "closest triangle " << h.triangle << " is not among the reference's";
}

}  // namespace

TEST(TriangleBvh, RandomSoupMatchesBruteForce) {
  const TriMesh m = test::random_soup(300, 4.f, 11);
  TriangleBvh bvh;
  bvh.build(m.positions, m.triangles, TriangleBvh::Usage::Static);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-6.f, 6.f);
  for (int k = 0; k < 3000; ++k) check_query(bvh, m, {u(rng), u(rng), u(rng)}, 1.0f);
}

TEST(TriangleBvh, UnboundedQueryAlwaysFindsTheClosest) {
  const TriMesh m = test::random_terrain(20, 10.f, 0.5f, 5);
  TriangleBvh bvh;
  bvh.build(m.positions, m.triangles, TriangleBvh::Usage::Static);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-12.f, 12.f);
  for (int k = 0; k < 1000; ++k)
    check_query(bvh, m, {u(rng), u(rng), u(rng)}, std::numeric_limits<float>::infinity());
}

TEST(TriangleBvh, RefitFollowsMovedVertices) {
  TriMesh m = test::random_terrain(16, 8.f, 0.3f, 9);
  TriangleBvh bvh;
  bvh.build(m.positions, m.triangles, TriangleBvh::Usage::Dynamic);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-5.f, 5.f);
  for (int step = 0; step < 3; ++step) {
    for (auto& p : m.positions) p.z += 0.4f * std::sin(p.x + float(step));
    bvh.update(m.positions);
    for (int k = 0; k < 300; ++k) check_query(bvh, m, {u(rng), u(rng), u(rng) * 0.4f}, 1.5f);
  }
}

TEST(TriangleBvh, TiesGoToTheLowestTriangleIndex) {
  // Two triangles share the edge (0,0,0)-(2,0,0); the query is equally close to both.
  const std::vector<glm::vec3> v = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (int order = 0; order < 2; ++order) {
    std::vector<glm::uvec3> t = {{0, 1, 2}, {0, 3, 1}};
    if (order) std::swap(t[0], t[1]);
    TriangleBvh bvh;
    bvh.build(v, t, TriangleBvh::Usage::Static);
    ClosestHit h;
    ASSERT_TRUE(bvh.closest({1, 0, 1}, 2.f, h));
    EXPECT_EQ(h.triangle, 0u);
    EXPECT_EQ(h.distance2, 1.f);
  }
}

TEST(TriangleBvh, InclusiveRadiusAndEmptyMesh) {
  const TriMesh m = test::grid_plate(2, 2, 2.f, 2.f);
  TriangleBvh bvh;
  bvh.build(m.positions, m.triangles, TriangleBvh::Usage::Static);
  ClosestHit h;
  EXPECT_TRUE(bvh.closest({1, 1, 1.25f}, 1.25f, h));
  EXPECT_EQ(h.distance2, 1.5625f);
  EXPECT_TRUE(bvh.closest({1, 1, 0}, 0.f, h));  // on the surface, zero radius
  EXPECT_FALSE(bvh.closest({1, 1, 1}, -1.f, h));
  TriangleBvh empty;
  empty.build({}, {}, TriangleBvh::Usage::Static);
  EXPECT_FALSE(empty.closest({0, 0, 0}, 10.f, h));
  EXPECT_FALSE(empty.segment_blocked({0, 0, 1}, {0, 0, -1}));
}

TEST(TriangleBvh, SegmentBlocked) {
  const TriMesh m = test::grid_plate(2, 2, 2.f, 2.f);
  TriangleBvh bvh;
  bvh.build(m.positions, m.triangles, TriangleBvh::Usage::Static);
  EXPECT_TRUE(bvh.segment_blocked({0.5f, 0.7f, 1.f}, {0.5f, 0.7f, -1.f}));
  EXPECT_FALSE(bvh.segment_blocked({0.5f, 0.7f, 1.f}, {0.5f, 0.7f, 0.5f}));
  EXPECT_FALSE(bvh.segment_blocked({3.f, 0.7f, 1.f}, {3.f, 0.7f, -1.f}));
}

TEST(TriangleBvh, RejectsOutOfRangeIndices) {
  TriangleBvh bvh;
  const std::vector<glm::vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::uvec3> t = {{0, 1, 3}};
  EXPECT_THROW(bvh.build(v, t, TriangleBvh::Usage::Static), std::invalid_argument);
}

// closest_and_collect against closest, and against every triangle measured by closest_on_prepared with
// collect's radius min(d + margin, cap) + margin (padded as collect pads it).
TEST(TriangleBvh, ClosestAndCollectGiveClosestAndCollectInOneQuery) {
  const TriMesh m = test::random_soup(300, 4.f, 17);
  TriangleBvh bvh;
  bvh.build(m.positions, m.triangles, TriangleBvh::Usage::Dynamic);
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-6.f, 6.f), w(0.f, 1.f);
  size_t found = 0, entries = 0;
  for (int k = 0; k < 2000; ++k) {
    const glm::vec3 q(u(rng), u(rng), u(rng));
    const float radius = k % 10 == 0 ? std::numeric_limits<float>::infinity() : 2.f * w(rng);
    const float margin = k % 7 == 0 ? 0.f : 0.5f * w(rng), cap = 2.f * w(rng);
    ClosestHit want, got;
    const bool want_found = bvh.closest(q, radius, want);
    std::vector<std::pair<float, uint32_t>> out = {{-1.f, 7u}};  // kept: the entries are appended
    ASSERT_EQ(bvh.closest_and_collect(q, radius, margin, cap, got, out), want_found) << k;
    ASSERT_EQ(out.front(), std::make_pair(-1.f, 7u));
    if (!want_found) {
      ASSERT_EQ(out.size(), 1u) << k;
      continue;
    }
    ++found;
    ASSERT_EQ(got.triangle, want.triangle) << k;
    ASSERT_EQ(got.distance2, want.distance2) << k;
    ASSERT_EQ(got.b1, want.b1) << k;
    ASSERT_EQ(got.b2, want.b2) << k;
    const float r = std::min(std::sqrt(want.distance2) + margin, cap) + margin;
    const float padded = r * (1.f + 1e-5f) + 1e-30f;
    std::vector<std::pair<float, uint32_t>> brute;
    for (uint32_t t = 0; t < m.triangles.size(); ++t) {
      const glm::uvec3 i = m.triangles[t];
      const auto cp = proximity::closest_on_prepared(
          q, proximity::prepare_triangle(m.positions[i.x], m.positions[i.y], m.positions[i.z]));
      const float d2 = glm::dot(cp.point - q, cp.point - q);
      if (d2 <= padded * padded) brute.push_back({std::sqrt(d2), t});
    }
    out.erase(out.begin());
    std::sort(out.begin(), out.end());
    std::sort(brute.begin(), brute.end());
    ASSERT_EQ(out, brute) << k;
    entries += out.size();
  }
  EXPECT_GT(found, 500u);
  EXPECT_GT(entries, 2 * found);
}
