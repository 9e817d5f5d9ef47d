// proximity.filter behaviour with hand-derived expectations: UVs, the far side of thin parts,
// deforming scratchees, weights and directions, stroke links, determinism and bad settings.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <random>
#include <sstream>

#include "proximity/contact_extract.h"
#include "proximity/uv_islands.h"
#include "test_meshes.h"
#include "test_samples.h"
#include "texgraph/node.h"

using namespace texgraph;
using proximity::ProximitySettings;
using proximity::Side;

namespace {

TriMesh one_triangle() {
  TriMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  m.uv_sets = {{{0.1f, 0.1f}, {0.5f, 0.1f}, {0.1f, 0.9f}}};
  m.triangles = {{0, 1, 2}};
  return m;
}

Contacts run(const test::TestSamples& s, ProximitySettings cfg) {
  return *proximity::filter_contacts(s, cfg).contacts;
}

}  // namespace

TEST(FilterUv, KnownPointLandsAtKnownUv) {
  // (0.5, 0.5, 0) has barycentrics (0.5, 0.25, 0.25): uv = 0.5*(0.1,0.1) + 0.25*(0.5,0.1) + 0.25*(0.1,0.9).
  test::TestSamples s;
  s.scratchee = one_triangle();
  s.set_times(1);
  s.points = {{{0.5f, 0.5f, 0.2f}}};
  ProximitySettings cfg;
  cfg.threshold = 1.f;
  const Contacts c = run(s, cfg);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c.uv[0].x, 0.2f, 1e-6f);
  EXPECT_NEAR(c.uv[0].y, 0.3f, 1e-6f);
  EXPECT_NEAR(c.distance[0], 0.2f, 1e-6f);
  EXPECT_EQ(c.triangle[0], 0u);
  EXPECT_NEAR(glm::length(c.position[0] - glm::vec3(0.5f, 0.5f, 0.f)), 0.f, 1e-6f);
}

TEST(FilterUv, KnownPointUnderATransform) {
  // translate(10,0,0) * rotateZ(90 deg) * scale(2): local (0.5,0.5,0) -> (1,1,0) -> (-1,1,0) -> (9,1,0);
  // the local +z normal stays +z. A point 0.4 above it is 0.4 away, at uv (0.2, 0.3).
  test::TestSamples s;
  s.scratchee = one_triangle();
  s.set_times(2);
  s.transform = [](size_t t) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 0, 0));
    if (t == 0) return glm::dmat4(1.0);  // a different placement at the first time: reference space differs
    m = glm::rotate(m, glm::radians(90.0), glm::dvec3(0, 0, 1));
    return glm::scale(m, glm::dvec3(2.0));
  };
  s.points = {{{50.f, 50.f, 50.f}}, {{9.f, 1.f, 0.4f}}};
  ProximitySettings cfg;
  cfg.threshold = 1.f;
  const Contacts c = run(s, cfg);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c.uv[0].x, 0.2f, 1e-5f);
  EXPECT_NEAR(c.uv[0].y, 0.3f, 1e-5f);
  EXPECT_NEAR(c.distance[0], 0.4f, 1e-5f);
  EXPECT_NEAR(glm::length(c.position[0] - glm::vec3(9.f, 1.f, 0.f)), 0.f, 1e-5f);
}

TEST(FilterSide, ThinPlateFarSideGetsNothing) {
  // Two faces 0.1 apart (top z = 0.05, u < 0.5; bottom z = -0.05, u >= 0.5), threshold 1. Points
  // near the top face: above it up to the threshold, on it, and slightly into it.
  test::TestSamples s;
  s.scratchee = test::thin_plate(8, 4.f, 0.1f);
  s.set_times(1);
  std::vector<glm::vec3> pts;
  const float heights[] = {-0.04f, -0.02f, 0.f, 0.05f, 0.3f, 0.6f, 0.9f, 0.95f, 1.2f};
  for (float x = 0.25f; x < 4.f; x += 0.5f)
    for (float y = 0.25f; y < 4.f; y += 0.5f)
      for (float h : heights) pts.push_back({x, y, 0.05f + h});
  s.points = {pts};
  for (auto normal : {proximity::NormalSource::Geometric, proximity::NormalSource::Shading}) {
    ProximitySettings cfg;
    cfg.threshold = 1.f;
    cfg.normal = normal;
    const Contacts c = run(s, cfg);
    EXPECT_EQ(c.size(), 64u * 8u);  // every point but the 1.2 ones
    for (size_t i = 0; i < c.size(); ++i) {
      EXPECT_LT(c.uv[i].x, 0.5f) << "contact on the bottom face";
      const float h = pts[c.point_id[i]].z - 0.05f;
      EXPECT_NEAR(c.distance[i], h, 1e-6f);  // signed: negative inside
      EXPECT_NEAR(c.depth[i], 1.f - h, 1e-6f);
    }
  }
  // Points near the bottom face from below: bottom only.
  for (auto& p : s.points[0]) p.z = -p.z;
  const Contacts c = run(s, ProximitySettings{1.f});
  EXPECT_EQ(c.size(), 64u * 8u);
  for (size_t i = 0; i < c.size(); ++i) EXPECT_GE(c.uv[i].x, 0.5f);
}

TEST(FilterSide, BothSidesIsTheThesisBehaviour) {
  // A point 0.07 into the 0.1 plate is 0.03 from the bottom face: the thesis maps it there.
  test::TestSamples s;
  s.scratchee = test::thin_plate(4, 4.f, 0.1f);
  s.set_times(1);
  s.points = {{{1.1f, 1.3f, 0.05f - 0.07f}, {1.1f, 1.3f, 0.5f}}};
  ProximitySettings both{1.f, Side::Both};
  Contacts c = run(s, both);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_GE(c.uv[0].x, 0.5f);
  EXPECT_NEAR(c.distance[0], 0.03f, 1e-6f);  // unsigned with "both"
  EXPECT_LT(c.uv[1].x, 0.5f);
  // Outer: seen from the bottom face the point is 0.03 inside: kept with the default tolerance
  // (0.5), dropped with a tolerance below 0.03.
  ProximitySettings outer{1.f, Side::Outer};
  c = run(s, outer);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c.distance[0], -0.03f, 1e-6f);
  outer.penetration = 0.02f;
  c = run(s, outer);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.point_id[0], 1u);
}

TEST(FilterDeforming, RisingPlate) {
  // Plate vertices at z = 0.1 t; a fixed point at z = 1; threshold 0.55: contacts from t = 5 on.
  test::TestSamples s;
  s.scratchee = test::grid_plate(3, 3, 3.f, 3.f);
  s.rigid = false;
  s.set_times(10, 10.0);
  const TriMesh base = s.scratchee;
  s.deformed = [base](size_t t) {
    auto w = base.positions;
    for (auto& p : w) p.z = 0.1f * float(t), p.x += 0.05f * float(t);  // rises and slides +x
    return w;
  };
  s.points.assign(10, {{1.4f, 1.6f, 1.f}});
  ProximitySettings cfg{0.55f};
  const Contacts c = run(s, cfg);
  ASSERT_EQ(c.size(), 5u);
  for (size_t k = 0; k < 5; ++k) {
    const float t = float(k + 5);
    EXPECT_NEAR(c.distance[k], 1.f - 0.1f * t, 1e-5f);
    EXPECT_FLOAT_EQ(c.time[k], float(s.time_list[k + 5]));
    // The surface slides +x under a still point: the point moves -x relative to it, u = x / 3 decreases.
    EXPECT_NEAR(c.direction[k].x, -1.f, 1e-5f);
    EXPECT_NEAR(c.direction[k].y, 0.f, 1e-5f);
    // Relative tangential speed 0.05 per time step (0.5 units/s at 10 fps) times 0.1 s.
    EXPECT_NEAR(c.wear[k], c.depth[k] * 0.05f, 1e-5f);
    EXPECT_NEAR(c.uv[k].x, (1.4f - 0.05f * t) / 3.f, 1e-5f);
    EXPECT_EQ(c.previous[k], k == 0 ? -1 : int32_t(k - 1));
  }
}

TEST(FilterWeights, SlidingPointOnStaticPlate) {
  // UV u along y, v along x (rotated mapping). The point slides +x at 2 units/s while pressing in.
  test::TestSamples s;
  s.scratchee.positions = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}};
  s.scratchee.uv_sets = {{{0, 0}, {0, 1}, {1, 1}, {1, 0}}};
  s.scratchee.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.set_times(3, 25.0);
  s.points = {{{1, 1, 0.5f}}, {{1.08f, 1, 0.5f}}, {{1.16f, 1, 0.5f}}};
  s.velocities.assign(3, {{2.f, 0.f, -1.f}});
  const Contacts c = run(s, ProximitySettings{1.f});
  ASSERT_EQ(c.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(c.direction[k].x, 0.f, 1e-6f);
    EXPECT_NEAR(c.direction[k].y, 1.f, 1e-6f);
    EXPECT_NEAR(c.depth[k], 0.5f, 1e-6f);
    EXPECT_NEAR(c.wear[k], 0.5f * 2.f * 0.04f, 1e-6f);  // depth * |v_tan| * dt
  }
}

TEST(FilterWeights, MovingRigidScratcheeUnderStillPoint) {
  // The plate translates +y at 3 units/s; the still point slides -y relative to it: u = x/4, v = y/4.
  test::TestSamples s;
  s.scratchee = test::grid_plate(4, 4, 4.f, 4.f);
  s.set_times(4, 10.0);
  s.transform = [&s](size_t t) {
    return glm::translate(glm::dmat4(1.0), glm::dvec3(0, 3.0 * s.time_list[t], 0));
  };
  s.points.assign(4, {{2.f, 2.5f, 0.25f}});
  s.velocities.assign(4, {{0.f, 0.f, 0.f}});
  const Contacts c = run(s, ProximitySettings{1.f});
  ASSERT_EQ(c.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(c.direction[k].x, 0.f, 1e-5f);
    EXPECT_NEAR(c.direction[k].y, -1.f, 1e-5f);
    EXPECT_NEAR(c.wear[k], 0.75f * 3.f * 0.1f, 1e-4f);
    const double y_local = 2.5 - 3.0 * s.time_list[k];
    EXPECT_NEAR(c.uv[k].y, y_local / 4.0, 1e-5);
  }
  // Pressing straight in has no tangential part: direction unknown, no wear.
  s.transform = nullptr;
  s.velocities.assign(4, {{0.f, 0.f, -2.f}});
  const Contacts d = run(s, ProximitySettings{1.f});
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(d.direction[k], glm::vec2(0.f));
    EXPECT_EQ(d.wear[k], 0.f);
  }
}

TEST(FilterStrokes, PreviousLinksWithinAnIslandAcrossChunks) {
  // Island A: [0,2]x[0,2], UV u in [0,0.5]; island B: [2,4]x[0,2], UV u in [0.5,1] (a seam at x = 2).
  test::TestSamples s;
  s.scratchee = test::grid_plate(2, 2, 2.f, 2.f, 0.f, {0, 0}, {0.5f, 1});
  test::append_mesh(s.scratchee, test::grid_plate(2, 2, 2.f, 2.f, 0.f, {0.55f, 0}, {1, 1}, 2.f, 0.f));
  s.pairs = 2;
  s.set_times(8);
  // Point 0 walks +x (crosses to B at t = 4), lifts off at t = 5; point 1 stays.
  for (int t = 0; t < 8; ++t) {
    const float z = t == 5 ? 3.f : 0.5f;
    s.points.push_back({{0.25f + 0.5f * float(t), 1.f, z}, {1.f, 1.f, 0.5f}});
  }
  // Expected per time: [point0 contact?, link of point0, link of point1] indices computed by hand:
  // per time and pair, contacts are point0 then point1 (pairs 0 and 1 see the same points).
  ProximitySettings cfg{1.f};
  Contacts ref;
  for (size_t chunk : {1u, 2u, 3u, 100u}) {
    cfg.chunk_times = chunk;
    cfg.chunks_in_flight = chunk == 2 ? 1 : 4;
    const Contacts c = run(s, cfg);
    ASSERT_EQ(c.size(), 4u * 8u - 2u);
    // Layout of indices: time t < 5 has 4 contacts at 4t..4t+3 (pair0 p0, pair0 p1, pair1 p0, pair1 p1);
    // t = 5 has 2 (p1 of each pair) at 20, 21; t >= 6 starts at 22 + 4 (t - 6).
    auto base = [](int t) { return t < 5 ? 4 * t : (t == 5 ? 20 : 22 + 4 * (t - 6)); };
    for (int t = 0; t < 8; ++t) {
      const int b = base(t);
      if (t == 5) {
        EXPECT_EQ(c.previous[size_t(b)], base(4) + 1);
        EXPECT_EQ(c.previous[size_t(b + 1)], base(4) + 3);
        continue;
      }
      const int pb = t == 0 ? -1 : base(t - 1);
      const bool p0_linked = t > 0 && t != 4 && t != 6;  // 4: crossed the seam, 6: came back down
      const int p1_off = t == 6 ? 0 : 1;                 // at t = 5 only p1 contacts exist
      EXPECT_EQ(c.previous[size_t(b)], p0_linked ? pb : -1) << "t=" << t;
      EXPECT_EQ(c.previous[size_t(b + 1)], t == 0 ? -1 : pb + p1_off) << "t=" << t;
      EXPECT_EQ(c.previous[size_t(b + 2)], p0_linked ? pb + 2 : -1) << "t=" << t;
      EXPECT_EQ(c.previous[size_t(b + 3)], t == 0 ? -1 : pb + (t == 6 ? 1 : 3)) << "t=" << t;
      EXPECT_EQ(c.pair[size_t(b + 2)], 1u);
    }
    if (chunk == 1) ref = c;
    EXPECT_EQ(c.previous, ref.previous);
    EXPECT_EQ(c.uv, ref.uv);
  }
}

TEST(FilterDeterminism, SameBytesForAnyThreadCountAndChunking) {
  test::TestSamples s;
  s.scratchee = test::random_terrain(30, 8.f, 0.5f, 8);
  s.rigid = false;
  s.set_times(40);
  const TriMesh base = s.scratchee;
  s.deformed = [base](size_t t) {
    auto w = base.positions;
    for (auto& p : w) p.z += 0.3f * std::sin(p.y + 0.2f * float(t));
    return w;
  };
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-4.f, 4.f);
  for (int t = 0; t < 40; ++t) {
    std::vector<glm::vec3> p;
    for (int i = 0; i < 300; ++i) p.push_back({u(rng), u(rng), 0.3f * u(rng)});
    s.points.push_back(p);
    s.velocities.push_back(std::vector<glm::vec3>(300, glm::vec3(1.f, 0.5f, 0.f)));
  }
  auto bytes = [](const Contacts& c) {
    std::ostringstream o;
    c.serialize(o);
    return o.str();
  };
  std::string one;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    one = bytes(run(s, ProximitySettings{1.f}));
  }
  ProximitySettings cfg{1.f};
  cfg.chunk_times = 3;
  cfg.chunks_in_flight = 2;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    EXPECT_EQ(bytes(run(s, ProximitySettings{1.f})), one);
    EXPECT_EQ(bytes(run(s, cfg)), one);
  }
  EXPECT_GT(one.size(), 1000u);
}

TEST(FilterSettings, RejectsBadValuesNamingTheSetting) {
  test::TestSamples s;
  s.scratchee = one_triangle();
  s.set_times(1);
  s.points = {{{0, 0, 0}}};
  auto input_of = [&](ProximitySettings cfg) -> std::optional<proximity::ProximityInput> {
    try {
      proximity::filter_contacts(s, cfg);
    } catch (const proximity::ProximityError& e) {
      return e.input();
    }
    return std::nullopt;
  };
  using proximity::ProximityInput;
  EXPECT_EQ(input_of({std::numeric_limits<float>::quiet_NaN()}), ProximityInput::Threshold);
  EXPECT_EQ(input_of({std::numeric_limits<float>::infinity()}), ProximityInput::Threshold);
  EXPECT_EQ(input_of({-1.f}), ProximityInput::Threshold);
  ProximitySettings p{1.f};
  p.penetration = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(input_of(p), ProximityInput::Penetration);
  EXPECT_EQ(input_of({0.f}), std::nullopt);  // zero threshold is allowed: only touching points
}

TEST(FilterSettings, RejectsMalformedSamples) {
  test::TestSamples s;
  s.scratchee = one_triangle();
  s.set_times(1);
  s.points = {{{0, 0, 0}}};
  s.pairs = 2;
  s.scratchee_names = {"plate", "lid"};
  EXPECT_THROW(proximity::filter_contacts(s, {}), proximity::ProximityError);
  s.scratchee_names.clear();
  s.uv_set = 3;
  EXPECT_THROW(proximity::filter_contacts(s, {}), proximity::ProximityError);
  s.uv_set = 0;
  s.scratchee.triangles = {{0, 1, 7}};
  EXPECT_THROW(proximity::filter_contacts(s, {}), proximity::ProximityError);
}

TEST(FilterLayout, LayoutMatchesTheScratchee) {
  test::TestSamples s;
  s.scratchee = test::thin_plate(2, 1.f, 0.1f);
  s.set_times(1);
  s.points = {{}};
  const auto res = proximity::filter_contacts(s, {});
  EXPECT_EQ(res.layout->triangles, s.scratchee.triangles);
  EXPECT_EQ(res.layout->island, proximity::uv_islands(s.scratchee, 0));
  EXPECT_EQ(res.contacts->size(), 0u);
}

TEST(FilterProgress, ReportsInOrderAndCanBeInterrupted) {
  test::TestSamples s;
  s.scratchee = test::grid_plate(2, 2, 2.f, 2.f);
  s.set_times(40);
  s.points.assign(40, {{1.f, 1.f, 0.5f}});
  ProximitySettings cfg{1.f};
  cfg.chunk_times = 4;
  std::vector<double> seen;
  proximity::filter_contacts(s, cfg, [&](double f) { seen.push_back(f); });
  ASSERT_EQ(seen.size(), 10u);
  for (size_t i = 0; i < seen.size(); ++i) EXPECT_DOUBLE_EQ(seen[i], double(i + 1) / 10.0);
  struct Stop {};
  int calls = 0;
  EXPECT_THROW(proximity::filter_contacts(s, cfg,
                                          [&](double) {
                                            if (++calls == 3) throw Stop{};
                                          }),
               Stop);
}

TEST(FilterWeights, RotatedScaledAndMirroredScratchee) {
  // Plate [0,4]^2 with u = x/4, v = y/4 in local space. Each case: a world point 0.5 above the
  // plate moving so that, in local space, it slides along +x: the direction must be (1, 0) and
  // the point must count as outside (positive distance) even when the transform mirrors.
  struct Case {
    glm::dmat4 m;
    glm::vec3 point, velocity;
  };
  const glm::dmat4 rot = glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(0, 0, 1));
  const Case cases[] = {
      // rotate 90 about z, scale 2: local (1,1,0.25) -> (-2,2,0.5); local +x -> world +y
      {glm::scale(rot, glm::dvec3(2.0)), {-2.f, 2.f, 0.5f}, {0.f, 3.f, 0.f}},
      // mirror x: local (1,1,0.5) -> (-1,1,0.5); local +x -> world -x
      {glm::scale(glm::dmat4(1.0), glm::dvec3(-1, 1, 1)), {-1.f, 1.f, 0.5f}, {-2.f, 0.f, 0.f}},
  };
  for (const Case& k : cases) {
    test::TestSamples s;
    s.scratchee = test::grid_plate(4, 4, 4.f, 4.f);
    // Time 0 places the plate elsewhere (so reference space differs from world space); times 1 and 2
    // hold it still at m, so at time 2 the surface does not move.
    s.set_times(3);
    const glm::dmat4 m = k.m;
    s.transform = [m](size_t t) { return t == 0 ? glm::dmat4(1.0) : m; };
    s.points = {{{50.f, 50.f, 50.f}}, {{50.f, 50.f, 50.f}}, {k.point}};
    s.velocities = {{glm::vec3(0.f)}, {glm::vec3(0.f)}, {k.velocity}};
    for (auto normal : {proximity::NormalSource::Geometric, proximity::NormalSource::Shading}) {
      ProximitySettings cfg{1.f};
      cfg.normal = normal;
      const Contacts c = run(s, cfg);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c.distance[0], 0.5f, 1e-5f);
      EXPECT_NEAR(c.direction[0].x, 1.f, 1e-5f);
      EXPECT_NEAR(c.direction[0].y, 0.f, 1e-5f);
      EXPECT_NEAR(c.uv[0].x, 0.25f, 1e-5f);
      EXPECT_NEAR(c.uv[0].y, 0.25f, 1e-5f);
    }
  }
}
