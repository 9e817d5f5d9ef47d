// proximity.texels: texel rasterization in UV space, and the bake against brute force.
#include <gtest/gtest.h>

#include <set>

#include "proximity/texel_bake.h"
#include "proximity/texel_raster.h"
#include "test_meshes.h"
#include "test_samples.h"
#include "texgraph/node.h"

using namespace texgraph;
using proximity::Side;
using proximity::TexelSettings;

TEST(TexelRaster, FullSquareCoversEveryTexelOnceAtItsCentre) {
  const TriMesh m = test::grid_plate(3, 2, 1.f, 1.f);  // UV = unit square, 12 triangles
  const int W = 8, H = 4;
  const auto set = proximity::rasterize_texels(m.uv_sets[0], m.triangles, W, H, 2);
  ASSERT_EQ(set.texels.size(), size_t(W * H));
  std::set<std::pair<int, int>> seen;
  for (const auto& t : set.texels) {
    EXPECT_TRUE(seen.insert({t.x, t.y}).second);
    EXPECT_EQ(t.udim, 1001);
    EXPECT_FLOAT_EQ(t.uv.x, (float(t.x) + 0.5f) / W);
    EXPECT_FLOAT_EQ(t.uv.y, 1.f - (float(t.y) + 0.5f) / H);
    // The barycentrics reproduce the centre on the texel's triangle.
    const glm::uvec3 i = m.triangles[t.triangle];
    const auto& uv = m.uv_sets[0];
    const glm::vec2 p = (1.f - t.b1 - t.b2) * uv[i.x] + t.b1 * uv[i.y] + t.b2 * uv[i.z];
    EXPECT_NEAR(p.x, t.uv.x, 1e-6f);
    EXPECT_NEAR(p.y, t.uv.y, 1e-6f);
  }
  for (const auto& g : set.groups) {  // a group is one triangle within one 2x2 block
    for (uint32_t k = g.begin; k < g.end; ++k) {
      EXPECT_EQ(set.texels[k].triangle, g.triangle);
      EXPECT_EQ(set.texels[k].x / 2, set.texels[g.begin].x / 2);
      EXPECT_EQ(set.texels[k].y / 2, set.texels[g.begin].y / 2);
    }
  }
}

TEST(TexelRaster, HalfTriangleAndUdimTile) {
  // Triangle (1,0) (2,0) (1,1) in UV: tile 1002, texels with centre u' + v <= 1 (u' = u - 1).
  const std::vector<glm::vec2> uv = {{1, 0}, {2, 0}, {1, 1}};
  const std::vector<glm::uvec3> tris = {{0, 1, 2}};
  const int W = 10, H = 10;
  const auto set = proximity::rasterize_texels(uv, tris, W, H);
  size_t expected = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) expected += (x + 0.5) / W + (1 - (y + 0.5) / H) <= 1.0;
  EXPECT_EQ(set.texels.size(), expected);
  for (const auto& t : set.texels) {
    EXPECT_EQ(t.udim, 1002);
    EXPECT_GE(t.uv.x, 1.f);
  }
}

namespace {

// A flat square scratcher (two triangles) of side `s` centred at (cx, cy, z) at every time.
void square_scratcher(test::TestSamples& s, size_t times, float cx, float cy, float z, float side,
                      float dx = 0.f) {
  s.points.clear();
  for (size_t t = 0; t < times; ++t) {
    const float x = cx + dx * float(t), h = side / 2;
    s.points.push_back({{x - h, cy - h, z}, {x + h, cy - h, z}, {x + h, cy + h, z}, {x - h, cy + h, z}});
  }
  s.scratcher_tris = {{0, 1, 2}, {0, 2, 3}};
}

}  // namespace

TEST(TexelBake, MatchesBruteForce) {
  test::TestSamples s;
  s.scratchee = test::random_terrain(8, 4.f, 0.3f, 3);  // UV unit square over [-2,2]^2
  s.set_times(4);
  square_scratcher(s, 4, -1.f, 0.2f, 0.4f, 0.8f, 0.6f);
  s.points[2][1].z += 0.5f;  // tilt one corner at one time
  TexelSettings cfg;
  cfg.threshold = 0.6f;
  cfg.width = 48, cfg.height = 48;
  cfg.side = Side::Both;
  cfg.chunk_times = 3;
  const auto res = proximity::bake_texel_contacts(s, cfg);
  const Contacts& c = *res.contacts;
  const auto set = proximity::rasterize_texels(s.scratchee.uv_sets[0], s.scratchee.triangles, 48, 48);
  std::vector<glm::vec2> no_uv(4, glm::vec2(0.f));
  size_t k = 0, kept = 0;
  for (size_t t = 0; t < 4; ++t)
    for (uint32_t i = 0; i < set.texels.size(); ++i) {
      const auto& tx = set.texels[i];
      const glm::uvec3 tri = s.scratchee.triangles[tx.triangle];
      const auto& p = s.scratchee.positions;
      const glm::dvec3 x = (1.0 - tx.b1 - tx.b2) * glm::dvec3(p[tri.x]) +
                           double(tx.b1) * glm::dvec3(p[tri.y]) + double(tx.b2) * glm::dvec3(p[tri.z]);
      const auto ref = test::brute_force(x, s.points[t], s.scratcher_tris, no_uv);
      const bool here = k < c.size() && c.point_id[k] == i && c.time[k] == float(s.time_list[t]);
      if (std::abs(ref.distance - cfg.threshold) < 1e-5) {
        k += here;
        continue;
      }
      ASSERT_EQ(here, ref.distance <= cfg.threshold) << "t=" << t << " texel " << i << " d=" << ref.distance;
      if (!here) continue;
      EXPECT_NEAR(c.distance[k], ref.distance, 1e-5);
      EXPECT_EQ(c.uv[k], tx.uv);
      EXPECT_EQ(c.triangle[k], tx.triangle);
      EXPECT_LT(glm::length(glm::dvec3(c.position[k]) - x), 1e-5);
      EXPECT_EQ(c.previous[k], -1);
      ++k, ++kept;
    }
  EXPECT_EQ(k, c.size());
  EXPECT_GT(kept, 100u);
}

// A long sweep baked in one chunk of times: groups the square left behind or has not reached skip
// frames on a distance bound carried from frame to frame; every contact still matches brute force.
TEST(TexelBake, SweepInOneChunkMatchesBruteForce) {
  test::TestSamples s;
  s.scratchee = test::random_terrain(8, 4.f, 0.3f, 3);  // UV unit square over [-2,2]^2
  const size_t times = 24;
  s.set_times(times);
  square_scratcher(s, times, -2.5f, -0.3f, 0.4f, 0.6f, 0.2f);
  TexelSettings cfg;
  cfg.threshold = 0.5f;
  cfg.width = 40, cfg.height = 40;
  cfg.side = Side::Both;
  cfg.chunk_times = times;
  const auto res = proximity::bake_texel_contacts(s, cfg);
  const Contacts& c = *res.contacts;
  const auto set = proximity::rasterize_texels(s.scratchee.uv_sets[0], s.scratchee.triangles, 40, 40);
  std::vector<glm::vec2> no_uv(4, glm::vec2(0.f));
  size_t k = 0, kept = 0;
  for (size_t t = 0; t < times; ++t)
    for (uint32_t i = 0; i < set.texels.size(); ++i) {
      const auto& tx = set.texels[i];
      const glm::uvec3 tri = s.scratchee.triangles[tx.triangle];
      const auto& p = s.scratchee.positions;
      const glm::dvec3 x = (1.0 - tx.b1 - tx.b2) * glm::dvec3(p[tri.x]) +
                           double(tx.b1) * glm::dvec3(p[tri.y]) + double(tx.b2) * glm::dvec3(p[tri.z]);
      const auto ref = test::brute_force(x, s.points[t], s.scratcher_tris, no_uv);
      const bool here = k < c.size() && c.point_id[k] == i && c.time[k] == float(s.time_list[t]);
      if (std::abs(ref.distance - cfg.threshold) < 1e-5) {
        k += here;
        continue;
      }
      ASSERT_EQ(here, ref.distance <= cfg.threshold) << "t=" << t << " texel " << i << " d=" << ref.distance;
      if (!here) continue;
      EXPECT_NEAR(c.distance[k], ref.distance, 1e-5);
      ++k, ++kept;
    }
  EXPECT_EQ(k, c.size());
  EXPECT_GT(kept, 1000u);
}

TEST(TexelBake, ThinPlateFarSideGetsNothing) {
  // A scratcher square hovering 0.3 above the top face of a 0.1 plate, threshold 1: the bottom
  // face's texels are within 0.4..1 of it, but only through the plate.
  test::TestSamples s;
  s.scratchee = test::thin_plate(8, 4.f, 0.1f);  // top: u < 0.5, bottom: u >= 0.5
  s.set_times(2);
  square_scratcher(s, 2, 2.f, 2.f, 0.05f + 0.3f, 1.f);
  TexelSettings cfg;
  cfg.threshold = 1.f;
  cfg.width = cfg.height = 64;
  cfg.side = Side::Both;
  size_t top = 0, bottom = 0;
  const auto both = proximity::bake_texel_contacts(s, cfg).contacts;
  for (const auto& uv : both->uv) (uv.x < 0.5f ? top : bottom)++;
  EXPECT_GT(top, 0u);
  EXPECT_GT(bottom, 0u) << "with side 'both' the far side is reached (the thesis' complaint)";
  for (float pen : {-1.f, 0.2f, 2.f}) {  // even a tolerance bigger than the gap: the plate is in the way
    cfg.side = Side::Outer;
    cfg.penetration = pen;
    const auto c = proximity::bake_texel_contacts(s, cfg).contacts;
    size_t top2 = 0;
    for (size_t i = 0; i < c->size(); ++i) {
      EXPECT_LT(c->uv[i].x, 0.5f) << "bottom-face texel with penetration " << pen;
      top2 += c->uv[i].x < 0.5f;
    }
    EXPECT_EQ(top2, top);
  }
}

TEST(TexelBake, PenetratingScratcherCountsOnTheNearFace) {
  // The square dips 0.04 into the top face (z = 0.01): texels under it are 0.04 behind... seen from
  // the top face the scratcher is inside: negative distance, kept within the tolerance.
  test::TestSamples s;
  s.scratchee = test::thin_plate(8, 4.f, 0.1f);
  s.set_times(1);
  square_scratcher(s, 1, 2.f, 2.f, 0.01f, 1.f);
  TexelSettings cfg;
  cfg.threshold = 0.5f;
  cfg.width = cfg.height = 64;
  const auto c = proximity::bake_texel_contacts(s, cfg).contacts;
  size_t under = 0;
  for (size_t i = 0; i < c->size(); ++i) {
    if (std::abs(c->position[i].x - 2.f) < 0.45f && std::abs(c->position[i].y - 2.f) < 0.45f &&
        c->uv[i].x < 0.5f) {
      ++under;
      EXPECT_NEAR(c->distance[i], -0.04f, 1e-5f);
      EXPECT_NEAR(c->depth[i], 0.54f, 1e-5f);
    }
  }
  EXPECT_GT(under, 20u);
  cfg.penetration = 0.03f;
  const auto d = proximity::bake_texel_contacts(s, cfg).contacts;
  for (size_t i = 0; i < d->size(); ++i) EXPECT_GE(d->distance[i], -0.03f);
}

TEST(TexelBake, SlidingScratcherDirectionAndWear) {
  // Square 0.2 above a static plate (u = x/4), moving +x by 0.1 per time at 10 fps: 1 unit/s.
  test::TestSamples s;
  s.scratchee = test::grid_plate(4, 4, 4.f, 4.f);
  s.set_times(3, 10.0);
  square_scratcher(s, 3, 1.5f, 2.f, 0.2f, 0.5f, 0.1f);
  TexelSettings cfg;
  cfg.threshold = 0.3f;
  cfg.width = cfg.height = 32;
  const auto c = proximity::bake_texel_contacts(s, cfg).contacts;
  ASSERT_GT(c->size(), 0u);
  for (size_t i = 0; i < c->size(); ++i) {
    EXPECT_NEAR(c->direction[i].x, 1.f, 1e-5f);
    EXPECT_NEAR(c->direction[i].y, 0.f, 1e-5f);
    EXPECT_NEAR(c->wear[i], c->depth[i] * 1.f * 0.1f, 1e-5f);
  }
}

TEST(TexelBake, DeformingScratcheeFollowsItsVertices) {
  // The plate rises 0.1 per time under a still square at z = 0.5, threshold 0.25: contacts from t = 3.
  test::TestSamples s;
  s.scratchee = test::grid_plate(4, 4, 4.f, 4.f);
  s.rigid = false;
  const TriMesh base = s.scratchee;
  s.deformed = [base](size_t t) {
    auto w = base.positions;
    for (auto& p : w) p.z = 0.1f * float(t);
    return w;
  };
  s.set_times(6);
  square_scratcher(s, 6, 2.f, 2.f, 0.5f, 1.f);
  TexelSettings cfg;
  cfg.threshold = 0.25f;
  cfg.width = cfg.height = 16;
  const auto c = proximity::bake_texel_contacts(s, cfg).contacts;
  ASSERT_GT(c->size(), 0u);
  for (size_t i = 0; i < c->size(); ++i) {
    const int t = int(std::lround(c->time[i] * 24.0)) - 1;
    EXPECT_GE(t, 3);
    EXPECT_NEAR(c->position[i].z, 0.1f * float(t), 1e-6f);
  }
}

namespace {
// Forwards to a TestSamples but does not offer the scratcher's surface.
class PointsOnlySamples final : public Samples {
 public:
  explicit PointsOnlySamples(const test::TestSamples& s) : s_(s) {}
  size_t byte_size() const override { return 0; }
  bool serialize(std::ostream&) const override { return false; }
  size_t pair_count() const override { return s_.pair_count(); }
  Pair pair(size_t p) const override { return s_.pair(p); }
  const std::vector<double>& times() const override { return s_.times(); }
  const std::vector<double>& frames() const override { return s_.frames(); }
  size_t point_count(size_t p) const override { return s_.point_count(p); }
  void scratcher_points(size_t p, size_t t, std::vector<glm::vec3>& a,
                        std::vector<glm::vec3>& b) const override {
    s_.scratcher_points(p, t, a, b);
  }
  const TriMesh& scratchee_mesh(size_t p) const override { return s_.scratchee_mesh(p); }
  int scratchee_uv_set(size_t p) const override { return s_.scratchee_uv_set(p); }
  bool scratchee_rigid(size_t p) const override { return s_.scratchee_rigid(p); }
  glm::dmat4 scratchee_transform(size_t p, size_t t) const override { return s_.scratchee_transform(p, t); }
  void scratchee_world_positions(size_t p, size_t t, std::vector<glm::vec3>& o) const override {
    s_.scratchee_world_positions(p, t, o);
  }

 private:
  const test::TestSamples& s_;
};
}  // namespace

TEST(TexelBake, ExplainsMissingScratcherSurfaceAndBadResolution) {
  test::TestSamples s;
  s.scratchee = test::grid_plate(1, 1, 1.f, 1.f);
  s.set_times(1);
  square_scratcher(s, 1, 0.5f, 0.5f, 0.1f, 0.2f);
  PointsOnlySamples points_only(s);
  try {
    proximity::bake_texel_contacts(points_only, {});
    FAIL() << "expected ProximityError";
  } catch (const proximity::ProximityError& e) {
    EXPECT_EQ(e.input(), proximity::ProximityInput::Samples);
    EXPECT_NE(std::string(e.what()).find("surface"), std::string::npos);
  }
  TexelSettings cfg;
  cfg.width = 0;
  try {
    proximity::bake_texel_contacts(s, cfg);
    FAIL() << "expected ProximityError";
  } catch (const proximity::ProximityError& e) {
    EXPECT_EQ(e.input(), proximity::ProximityInput::Resolution);
  }
}
