// closest_on_triangle and closest_on_prepared against the independent projection-and-clamp reference.
#include "proximity/closest_point.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_meshes.h"

using namespace texgraph;
using texgraph::proximity::closest_on_triangle;
using texgraph::proximity::TrianglePoint;

namespace {
// Each test runs on both kernels: the BVH's callbacks use the prepared one.
class ClosestPointKernel : public testing::TestWithParam<bool> {
 protected:
  TrianglePoint closest(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                        const glm::vec3& c) const {
    if (GetParam()) return proximity::closest_on_prepared(p, proximity::prepare_triangle(a, b, c));
    return closest_on_triangle(p, a, b, c);
  }
};
INSTANTIATE_TEST_SUITE_P(EricsonAndPrepared, ClosestPointKernel, testing::Bool());
}  // namespace

TEST_P(ClosestPointKernel, MatchesReferenceOnRandomTriangles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-3.f, 3.f);
  for (int k = 0; k < 20000; ++k) {
    const glm::vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const glm::vec3 p(u(rng), u(rng), u(rng));
    const auto r = closest(p, a, b, c);
    glm::dvec3 q(0.0), w(0.0);
    test::ref_closest(glm::dvec3(p), glm::dvec3(a), glm::dvec3(b), glm::dvec3(c), q, w);
    ASSERT_NEAR(glm::length(glm::dvec3(p) - glm::dvec3(r.point)), glm::length(glm::dvec3(p) - q), 1e-5) << k;
    // Barycentrics reproduce the point.
    const glm::vec3 x = (1.f - r.b1 - r.b2) * a + r.b1 * b + r.b2 * c;
    ASSERT_LT(glm::length(x - r.point), 1e-4f) << k;
    ASSERT_GE(r.b1, 0.f);
    ASSERT_GE(r.b2, 0.f);
    ASSERT_LE(r.b1 + r.b2, 1.f + 1e-6f);
  }
}

TEST_P(ClosestPointKernel, HandDerivedRegions) {
  const glm::vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  auto r = closest({0.5f, 0.5f, 3.f}, a, b, c);  // face
  EXPECT_EQ(r.point, glm::vec3(0.5f, 0.5f, 0.f));
  EXPECT_FLOAT_EQ(r.b1, 0.25f);
  EXPECT_FLOAT_EQ(r.b2, 0.25f);
  r = closest({-1, -1, 1}, a, b, c);  // vertex a
  EXPECT_EQ(r.point, a);
  r = closest({3, -1, 0}, a, b, c);  // vertex b
  EXPECT_EQ(r.point, b);
  r = closest({1, -5, 0}, a, b, c);  // edge ab
  EXPECT_EQ(r.point, glm::vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(r.b1, 0.5f);
  r = closest({2, 2, 0}, a, b, c);  // edge bc at its middle
  EXPECT_NEAR(r.point.x, 1.f, 1e-6f);
  EXPECT_NEAR(r.point.y, 1.f, 1e-6f);
}

TEST_P(ClosestPointKernel, DegenerateTrianglesGiveFiniteAnswers) {
  const glm::vec3 p(0.3f, 1.f, 0.f);
  // Collinear, and two coincident corners in each position.
  const glm::vec3 tris[][3] = {{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}},
                               {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}},
                               {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}},
                               {{1, 0, 0}, {0, 0, 0}, {0, 0, 0}},
                               {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
  for (const auto& t : tris) {
    const auto r = closest(p, t[0], t[1], t[2]);
    glm::dvec3 q(0.0), w(0.0);
    test::ref_closest(glm::dvec3(p), glm::dvec3(t[0]), glm::dvec3(t[1]), glm::dvec3(t[2]), q, w);
    EXPECT_NEAR(glm::length(glm::dvec3(p) - glm::dvec3(r.point)), glm::length(glm::dvec3(p) - q), 1e-6);
    EXPECT_TRUE(std::isfinite(r.b1) && std::isfinite(r.b2));
  }
}

// Slivers down to 1e-6 of their size and triangles up to 10^4 across, queries near them. In float,
// closest_on_triangle's region tests go wrong on such slivers (0.132 for a reference 0.094 at size 7.5
// in this set); the prepared kernel takes slivers in double and stays within float rounding.
TEST(ClosestPoint, PreparedKernelIsExactOnThinAndLargeTriangles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.f, 1.f), e(-6.f, 0.f);
  for (int k = 0; k < 20000; ++k) {
    const float scale = std::pow(10.f, 2.f + 2.f * u(rng));
    const glm::vec3 a = scale * glm::vec3(u(rng), u(rng), u(rng));
    const glm::vec3 b = scale * glm::vec3(u(rng), u(rng), u(rng));
    const glm::vec3 c =
        a + u(rng) * (b - a) + scale * std::pow(10.f, e(rng)) * glm::vec3(u(rng), u(rng), u(rng));
    const glm::vec3 p = a + (0.5f + u(rng)) * (b - a) + scale * 0.01f * glm::vec3(u(rng), u(rng), u(rng));
    const auto r = proximity::closest_on_prepared(p, proximity::prepare_triangle(a, b, c));
    glm::dvec3 q(0.0), w(0.0);
    test::ref_closest(glm::dvec3(p), glm::dvec3(a), glm::dvec3(b), glm::dvec3(c), q, w);
    // Float coordinates of magnitude `scale` carry about 1e-7 * scale of rounding each.
    ASSERT_NEAR(glm::length(glm::dvec3(p) - glm::dvec3(r.point)), glm::length(glm::dvec3(p) - q),
                1e-5 * scale)
        << k;
  }
}
