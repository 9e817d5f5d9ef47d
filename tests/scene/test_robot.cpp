// builtin:robot against its documented geometry (builtin_robot.h), by brute force: the body is the
// open cylinder r = body_radius around +Y, so a point beside it is |r - body_radius| away.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/builtin_robot.h"
#include "scene/lazy_samples.h"
#include "scene/scene_load.h"

using namespace texgraph::scene;

namespace {
std::shared_ptr<const LazySamples> robot(double noise, int sub = 8) {
  LoadOptions lo;
  lo.noise_amplitude_deg = noise;
  lo.subdivisions = sub;
  SampleSettings s;
  s.scratchee = {"body"};
  return LazySamples::create(load_scene("builtin:robot", lo), s);
}
}  // namespace

TEST(Robot, NamesUvsAndRoles) {
  auto s = robot(0);
  EXPECT_EQ(s->pair(0).scratcher, "arm");
  EXPECT_EQ(s->pair(0).scratchee, "body");
  EXPECT_TRUE(s->scratchee_rigid(0));
  const texgraph::TriMesh& body = s->scratchee_mesh(0);
  ASSERT_EQ(body.uv_sets.size(), 1u);
  const RobotGeometry g;
  for (size_t v = 0; v < body.positions.size(); ++v) {
    const glm::vec3 p = body.positions[v];
    EXPECT_NEAR(std::hypot(p.x, p.z), g.body_radius, 1e-5);
    EXPECT_NEAR(body.uv_sets[0][v].y, p.y / g.body_height, 1e-6);
    double ang = std::atan2(-p.z, p.x);
    if (ang < 0) ang += 2 * M_PI;
    const double u = body.uv_sets[0][v].x;
    EXPECT_NEAR(std::fmod(ang / (2 * M_PI) - u + 1.5, 1.0) - 0.5, 0.0, 1e-5);  // the seam's u = 1 is angle 0
  }
  // The arm is UV-mapped too (it can be a scratchee: arm against body, or body against arm).
  SampleSettings rev;
  rev.scratcher = {"body"};
  rev.scratchee = {"arm"};
  rev.first_frame = rev.last_frame = 1;
  EXPECT_EQ(LazySamples::create(load_scene("builtin:robot", {}), rev)->scratchee_mesh(0).uv_sets.size(), 1u);
  // Per-face UV islands split the box's corners, but vertex sampling counts each corner once:
  // (along + 1) rings of 4 corners.
  EXPECT_EQ(s->point_count(0), 9u * 4u);
}

TEST(Robot, TipGrazesTheBodyAndTheBandWrapsAroundWithoutGaps) {
  const RobotGeometry g;
  auto s = robot(0);
  std::vector<glm::vec3> P, V;
  std::vector<int> bins(100, 0);
  double vmin = 1, vmax = 0;
  for (size_t t = 0; t < s->times().size(); ++t) {
    s->scratcher_points(0, t, P, V);
    double rmin = 1e9;
    for (const auto& p : P) {
      const double r = std::hypot(p.x, p.z);
      rmin = std::min(rmin, r);
      if (std::abs(r - g.body_radius) > 1.5 || p.y < 0 || p.y > g.body_height) continue;
      double ang = std::atan2(-p.z, p.x);
      if (ang < 0) ang += 2 * M_PI;
      ++bins[size_t(ang / (2 * M_PI) * 100)];
      vmin = std::min(vmin, p.y / g.body_height), vmax = std::max(vmax, p.y / g.body_height);
    }
    // The inner tip corners sit at (body_radius - penetration, +-width/2) in the turret's frame.
    EXPECT_NEAR(rmin, std::hypot(g.body_radius - g.penetration, g.forearm_width / 2), 1e-4);
  }
  // The sweep covers 200 of 360 degrees around the body: 55 % of u, every 1 % bin inside it hit.
  int covered = 0;
  for (int b : bins) covered += b > 0;
  EXPECT_GE(covered, 54);
  EXPECT_LE(covered, 62);
  // The band sits around the contact height, wavy by the bob, and stays on the body.
  EXPECT_LT(vmin, g.contact_height() / g.body_height);
  EXPECT_GT(vmax, g.contact_height() / g.body_height);
  EXPECT_GT(vmin, 0.2);
  EXPECT_LT(vmax, 0.95);
}

TEST(Robot, NoiseLeavesSkips) {
  auto count = [](const LazySamples& s) {
    const RobotGeometry g;
    std::vector<glm::vec3> P, V;
    size_t n = 0;
    for (size_t t = 0; t < s.times().size(); ++t) {
      s.scratcher_points(0, t, P, V);
      for (const auto& p : P) n += std::abs(std::hypot(p.x, p.z) - g.body_radius) <= 1.5;
    }
    return n;
  };
  EXPECT_LT(count(*robot(30)), count(*robot(0)));
}
