// Per-contact arithmetic: side classification bounds and UV-space directions.
#include "proximity/contact_math.h"

#include <gtest/gtest.h>

#include <random>

using namespace texgraph::proximity;

TEST(ContactMath, WithinIsInclusiveOnBothBounds) {
  EXPECT_TRUE(within(1.5f, Side::Outer, 1.5f, 0.75f));
  EXPECT_TRUE(within(-0.75f, Side::Outer, 1.5f, 0.75f));
  EXPECT_FALSE(within(-0.76f, Side::Outer, 1.5f, 0.75f));
  EXPECT_FALSE(within(1.51f, Side::Outer, 1.5f, 0.75f));
  EXPECT_TRUE(within(-1.5f, Side::Both, 1.5f, 0.f));
  EXPECT_EQ(signed_distance(2.f, {0, 0, -1}, {0, 0, 1}), -2.f);
  EXPECT_EQ(signed_distance(2.f, {1, 0, 0}, {0, 0, 1}), 2.f);  // in the plane counts as outside
}

TEST(ContactMath, UvDisplacementHandDerived) {
  // Triangle (0,0,0) (2,0,0) (0,4,0) with UVs (0,0) (1,0) (0,1): u = x/2, v = y/4.
  const glm::vec3 a(0, 0, 0), b(2, 0, 0), c(0, 4, 0);
  const glm::vec2 ua(0, 0), ub(1, 0), uc(0, 1);
  const glm::vec2 d = uv_displacement(a, b, c, ua, ub, uc, {1, 1, 0});
  EXPECT_NEAR(d.x, 0.5f, 1e-6f);
  EXPECT_NEAR(d.y, 0.25f, 1e-6f);
  // A normal component is ignored (least squares in the plane).
  const glm::vec2 e = uv_displacement(a, b, c, ua, ub, uc, {1, 1, 5});
  EXPECT_NEAR(e.x, 0.5f, 1e-6f);
  EXPECT_NEAR(e.y, 0.25f, 1e-6f);
  const glm::vec2 dir = uv_direction(a, b, c, ua, ub, uc, {2, 2, 0}, {2, 2, 0});
  EXPECT_NEAR(dir.x, 0.5f / std::sqrt(0.3125f), 1e-6f);
  EXPECT_NEAR(dir.y, 0.25f / std::sqrt(0.3125f), 1e-6f);
  EXPECT_EQ(uv_direction(a, b, c, ua, ub, uc, {0, 0, 1}, {0, 0, 0}), glm::vec2(0.f));
  EXPECT_EQ(uv_displacement(a, b, a, ua, ub, uc, {1, 0, 0}), glm::vec2(0.f));  // degenerate
}

TEST(ContactMath, JacobianEqualsDisplacement) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-2.f, 2.f);
  for (int k = 0; k < 1000; ++k) {
    const glm::vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const glm::vec2 ua(u(rng), u(rng)), ub(u(rng), u(rng)), uc(u(rng), u(rng));
    const glm::vec3 v(u(rng), u(rng), u(rng));
    const glm::vec2 d = uv_displacement(a, b, c, ua, ub, uc, v), j = uv_jacobian(a, b, c, ua, ub, uc)(v);
    const float scale = 1.f + glm::length(d);
    ASSERT_NEAR(d.x, j.x, 1e-3f * scale) << k;
    ASSERT_NEAR(d.y, j.y, 1e-3f * scale) << k;
  }
}

TEST(ContactMath, SampleInterval) {
  const std::vector<double> t = {0.5, 0.75, 1.25};
  EXPECT_EQ(sample_interval(t, 0), 0.25);
  EXPECT_EQ(sample_interval(t, 2), 0.5);
  EXPECT_EQ(sample_interval({1.0}, 0), 0.0);
}
