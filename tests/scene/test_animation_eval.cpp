// Channel interpolation on hand-made tracks, with values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/animation_eval.h"

using namespace texgraph::scene;

namespace {
Track scalar_track(Interpolation i, std::vector<double> times, std::vector<double> values) {
  Track t;
  t.interpolation = i;
  t.width = 1;
  t.times = std::move(times);
  t.values = std::move(values);
  return t;
}
double at(const Track& t, double time) {
  double v;
  evaluate_track(t, time, false, &v);
  return v;
}
}  // namespace

TEST(AnimationEval, StepHoldsUntilTheNextKey) {
  const Track t = scalar_track(Interpolation::Step, {1, 2, 4}, {10, 20, 40});
  EXPECT_EQ(at(t, 0), 10);  // before the first key: clamped
  EXPECT_EQ(at(t, 1), 10);
  EXPECT_EQ(at(t, 1.999), 10);
  EXPECT_EQ(at(t, 2), 20);
  EXPECT_EQ(at(t, 3.9), 20);
  EXPECT_EQ(at(t, 4), 40);
  EXPECT_EQ(at(t, 100), 40);
}

TEST(AnimationEval, LinearBetweenKeys) {
  const Track t = scalar_track(Interpolation::Linear, {1, 2, 4}, {10, 20, 40});
  EXPECT_DOUBLE_EQ(at(t, 1.25), 12.5);
  EXPECT_DOUBLE_EQ(at(t, 3), 30);
  EXPECT_DOUBLE_EQ(at(t, 5), 40);
}

TEST(AnimationEval, CubicSplineUsesScaledTangents) {
  // Keys (t=0, v=0, out-tangent 2) and (t=2, v=1, in-tangent -1); td = 2. At u = 0.5:
  // h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125:
  // 0.5*0 + 0.125*2*2 + 0.5*1 + (-0.125)*2*(-1) = 0.5 + 0.5 + 0.25 = 1.25.
  const Track t = scalar_track(Interpolation::CubicSpline, {0, 2}, {9, 0, 2, -1, 1, 9});
  EXPECT_DOUBLE_EQ(at(t, 1), 1.25);
  EXPECT_DOUBLE_EQ(at(t, 0), 0);
  EXPECT_DOUBLE_EQ(at(t, 2), 1);
  // u = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875:
  // 0.140625*2*2 + 0.15625 + (-0.046875)*2*(-1) = 0.5625 + 0.15625 + 0.09375 = 0.8125.
  EXPECT_DOUBLE_EQ(at(t, 0.5), 0.8125);
}

TEST(AnimationEval, RotationSlerpTakesTheShortArc) {
  Track t;
  t.interpolation = Interpolation::Linear;
  t.width = 4;
  t.times = {0, 1};
  // 0 and 90 degrees about Z, the second stored negated (same rotation, opposite hemisphere).
  const double s = std::sin(M_PI / 4), c = std::cos(M_PI / 4);
  t.values = {0, 0, 0, 1, 0, 0, -s, -c};
  double q[4];
  evaluate_track(t, 0.5, true, q);
  // Halfway is 45 degrees about Z (up to sign): |w| = cos(22.5), |z| = sin(22.5), same sign.
  EXPECT_NEAR(std::abs(q[3]), std::cos(M_PI / 8), 1e-12);
  EXPECT_NEAR(std::abs(q[2]), std::sin(M_PI / 8), 1e-12);
  EXPECT_GT(q[2] * q[3], 0);
  SceneNode n;
  n.rotation = t;
  const glm::dmat4 m = local_transform(n, 0.5);
  EXPECT_NEAR(m[0][0], std::cos(M_PI / 4), 1e-12);
  EXPECT_NEAR(m[0][1], std::sin(M_PI / 4), 1e-12);
}

TEST(AnimationEval, UnanimatedPartsComeFromTheRestPose) {
  SceneNode n;
  n.rest_translation = {1, 2, 3};
  n.rest_scale = {2, 2, 2};
  n.rest = compose_trs(n.rest_translation, n.rest_rotation, n.rest_scale);
  n.translation.width = 3;
  n.translation.times = {0, 1};
  n.translation.values = {0, 0, 0, 10, 0, 0};
  const glm::dmat4 m = local_transform(n, 0.5);
  EXPECT_DOUBLE_EQ(m[3][0], 5);
  EXPECT_DOUBLE_EQ(m[3][1], 0);
  EXPECT_DOUBLE_EQ(m[0][0], 2);  // scale kept
}
