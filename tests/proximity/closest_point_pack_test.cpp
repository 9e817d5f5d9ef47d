// closest_on_pack against closest_on_prepared, bit for bit: the texel scan takes kPackWidth candidates per
// step and must pick exactly the triangle, point and barycentrics the scalar kernel gives.
#include "proximity/closest_point_pack.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <random>

using namespace texgraph;
using proximity::closest_on_pack;
using proximity::closest_on_prepared;
using proximity::kPackWidth;
using proximity::prepare_triangle;
using proximity::PreparedTriangle;

namespace {

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

// The kernel as CandidateScan's AVX2 clone builds it (no fused multiply-add in AVX2 either).
__attribute__((target("avx2"))) void closest_on_pack_avx2(const glm::vec3& q,
                                                          const proximity::TrianglePack& t,
                                                          proximity::PackPoint& out) {
  out = closest_on_pack(q, t);
}

// Packs `tris` (up to kPackWidth; the rest of the lanes empty) and checks every lane that is not a sliver
// against the scalar kernel at q; an empty lane's distance must be NaN. Returns the regions' count of
// lanes compared.
int expect_same_bits(const glm::vec3& q, const std::array<PreparedTriangle, kPackWidth>& tris, size_t used,
                     int k) {
  proximity::TrianglePack pack = proximity::empty_pack();
  for (size_t l = 0; l < used; ++l) proximity::set_lane(pack, l, tris[l]);
  const proximity::PackPoint r = closest_on_pack(q, pack);
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx2")) {
    proximity::PackPoint v;
    closest_on_pack_avx2(q, pack, v);
    for (size_t l = 0; l < kPackWidth; ++l) {
      const float a[] = {r.x[l], r.y[l], r.z[l], r.b1[l], r.b2[l], r.distance2[l]},
                  b[] = {v.x[l], v.y[l], v.z[l], v.b1[l], v.b2[l], v.distance2[l]};
      EXPECT_EQ(std::memcmp(a, b, sizeof(a)), 0) << k << " lane " << l << " (AVX2)";
    }
  }
#endif
  int compared = 0;
  for (size_t l = 0; l < kPackWidth; ++l) {
    if (l >= used) {
      EXPECT_TRUE(std::isnan(r.distance2[l])) << k << " lane " << l;
      continue;
    }
    EXPECT_EQ((pack.slivers >> l) & 1u, tris[l].sliver ? 1u : 0u);
    if (tris[l].sliver) continue;
    const proximity::TrianglePoint s = closest_on_prepared(q, tris[l]);
    const glm::vec3 d = s.point - q;
    const float d2 = glm::dot(d, d);
    EXPECT_EQ(bits(r.x[l]), bits(s.point.x)) << k << " lane " << l;
    EXPECT_EQ(bits(r.y[l]), bits(s.point.y)) << k << " lane " << l;
    EXPECT_EQ(bits(r.z[l]), bits(s.point.z)) << k << " lane " << l;
    EXPECT_EQ(bits(r.b1[l]), bits(s.b1)) << k << " lane " << l;
    EXPECT_EQ(bits(r.b2[l]), bits(s.b2)) << k << " lane " << l;
    EXPECT_EQ(bits(r.distance2[l]), bits(d2)) << k << " lane " << l;
    ++compared;
  }
  return compared;
}

}  // namespace

// Random triangles and queries around them: every Voronoi region occurs (vertices, edges, face).
TEST(ClosestPointPack, SameBitsAsScalarKernelOnRandomTriangles) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-3.f, 3.f);
  int compared = 0;
  for (int k = 0; k < 20000; ++k) {
    std::array<PreparedTriangle, kPackWidth> tris;
    for (auto& t : tris)
      t = prepare_triangle({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)});
    compared += expect_same_bits({u(rng), u(rng), u(rng)}, tris, 1 + size_t(k) % kPackWidth, k);
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GT(compared, 40000);
}

// Queries exactly at corners, on edges and on the face, and at large coordinates, where ties between
// regions' tests (a dot product exactly 0) decide.
TEST(ClosestPointPack, SameBitsOnRegionBoundariesAndLargeCoordinates) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-1.f, 1.f), w(0.f, 1.f);
  for (int k = 0; k < 20000; ++k) {
    const float scale = std::pow(10.f, 3.f * u(rng));
    const glm::vec3 off = 1000.f * glm::vec3(u(rng), u(rng), u(rng));
    std::array<PreparedTriangle, kPackWidth> tris;
    std::array<glm::vec3, 3> corners[kPackWidth];
    for (size_t l = 0; l < kPackWidth; ++l) {
      for (auto& c : corners[l]) c = off + scale * glm::vec3(u(rng), u(rng), u(rng));
      tris[l] = prepare_triangle(corners[l][0], corners[l][1], corners[l][2]);
    }
    // On a corner, on an edge or inside lane 0's triangle, or off its plane above those points.
    const auto& c = corners[0];
    const float s = w(rng), t = w(rng) * (1.f - s);
    const glm::vec3 on[] = {c[size_t(k) % 3], c[0] + s * (c[1] - c[0]), c[1] + s * (c[2] - c[1]),
                            c[0] + s * (c[1] - c[0]) + t * (c[2] - c[0])};
    glm::vec3 q = on[size_t(k / 3) % 4];
    if (k % 2) q += scale * glm::vec3(u(rng), u(rng), u(rng));
    expect_same_bits(q, tris, kPackWidth, k);
    if (testing::Test::HasFailure()) return;
  }
}

// Zero-area triangles with an extent are slivers (left to closest_on_prepared: flagged, not compared); a
// triangle shrunk to a point is not (its corner is the answer, compared), and near-slivers just above
// the threshold are compared.
TEST(ClosestPointPack, SliversAreFlaggedAndNearSliversMatch) {
  const glm::vec3 q(0.3f, 1.f, 0.2f);
  static_assert(kPackWidth >= 4);
  std::array<PreparedTriangle, kPackWidth> degenerate;
  degenerate[0] = prepare_triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  degenerate[1] = prepare_triangle({0, 0, 0}, {0, 0, 0}, {1, 0, 0});
  degenerate[2] = prepare_triangle({1, 0, 0}, {0, 0, 0}, {0, 0, 0});
  degenerate[3] = prepare_triangle({0, 0, 0}, {0, 0, 0}, {0, 0, 0});
  for (size_t l = 0; l < 3; ++l) EXPECT_TRUE(degenerate[l].sliver);
  EXPECT_FALSE(degenerate[3].sliver);
  EXPECT_EQ(expect_same_bits(q, degenerate, 4, 0), 1);
  std::array<PreparedTriangle, kPackWidth> thin;
  for (size_t l = 0; l < kPackWidth; ++l) {
    thin[l] = prepare_triangle({0, 0, 0}, {1, 0, 0}, {0.5f, 0.0125f + 0.01f * float(l), 0});
    EXPECT_FALSE(thin[l].sliver);
  }
  EXPECT_EQ(expect_same_bits(q, thin, kPackWidth, 1), int(kPackWidth));
  EXPECT_EQ(expect_same_bits({0.5f, 0.001f, 0.f}, thin, kPackWidth, 2), int(kPackWidth));
}
