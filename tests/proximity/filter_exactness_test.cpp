// proximity.filter's contacts against brute force over every triangle: distances and UVs to 1e-5
// and the identical set of kept contacts, for static, moving, scaled and deforming scratchees.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <random>

#include "proximity/contact_extract.h"
#include "test_meshes.h"
#include "test_samples.h"

using namespace texgraph;
using proximity::ProximitySettings;
using proximity::Side;

namespace {

std::vector<glm::vec3> world_mesh(const test::TestSamples& s, size_t t) {
  std::vector<glm::vec3> w;
  s.scratchee_world_positions(0, t, w);
  return w;
}

// Compares every (time, point) of `s` with the brute-force reference (side "both": unsigned).
void check_against_brute_force(const test::TestSamples& s, float threshold, double tol = 1e-5) {
  ProximitySettings cfg;
  cfg.threshold = threshold;
  cfg.side = Side::Both;
  cfg.chunk_times = 2;
  const auto res = proximity::filter_contacts(s, cfg);
  const Contacts& c = *res.contacts;
  std::map<std::pair<size_t, uint32_t>, size_t> got;  // (time index, point) -> contact
  size_t time_index = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    while (float(s.time_list[time_index]) != c.time[i]) ++time_index;
    got[{time_index, c.point_id[i]}] = i;
    // Contacts keep (time, point) order whatever order the queries ran in.
    if (i > 0 && c.time[i] == c.time[i - 1]) {
      ASSERT_LT(c.point_id[i - 1], c.point_id[i]) << "contact " << i;
    }
  }
  size_t kept = 0, judged = 0, unjudged_kept = 0;
  for (size_t t = 0; t < s.time_list.size(); ++t) {
    const auto w = world_mesh(s, t);
    for (uint32_t i = 0; i < s.points[t].size(); ++i) {
      const glm::dvec3 p(s.points[t][i]);
      const auto ref = test::brute_force(p, w, s.scratchee.triangles, s.scratchee.uv_sets[0]);
      const auto it = got.find({t, i});
      if (std::abs(ref.distance - threshold) < 1e-5) {  // float vs double may disagree here
        unjudged_kept += it != got.end();
        continue;
      }
      ++judged;
      const bool ref_kept = ref.distance <= threshold;
      ASSERT_EQ(it != got.end(), ref_kept) << "time " << t << " point " << i << " d=" << ref.distance;
      if (!ref_kept) continue;
      ++kept;
      const size_t k = it->second;
      ASSERT_NEAR(c.distance[k], ref.distance, tol);
      EXPECT_NEAR(c.depth[k], threshold - ref.distance, tol);
      const auto ties =
          test::near_ties(p, w, s.scratchee.triangles, s.scratchee.uv_sets[0], ref.distance, tol);
      bool matched = false;
      for (const auto& h : ties)
        if (h.triangle == c.triangle[k] && std::abs(h.uv.x - c.uv[k].x) < tol &&
            std::abs(h.uv.y - c.uv[k].y) < tol && glm::length(h.point - glm::dvec3(c.position[k])) < 10 * tol)
          matched = true;
      ASSERT_TRUE(matched) << "time " << t << " point " << i << ": uv " << c.uv[k].x << "," << c.uv[k].y
                           << " ref " << ref.uv.x << "," << ref.uv.y;
    }
  }
  EXPECT_EQ(kept + unjudged_kept, c.size());
  EXPECT_GT(kept, judged / 10) << "test should keep a fair share of its points";
  EXPECT_LT(kept, judged) << "test should also reject some";
}

std::vector<std::vector<glm::vec3>> random_points(size_t times, size_t n, float s, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-s, s);
  std::vector<std::vector<glm::vec3>> pts(times);
  for (auto& v : pts)
    for (size_t i = 0; i < n; ++i) v.push_back({u(rng), u(rng), u(rng)});
  return pts;
}

}  // namespace

TEST(FilterExactness, RandomSoupStatic) {
  test::TestSamples s;
  s.scratchee = test::random_soup(250, 4.f, 21);
  s.set_times(3);
  s.points = random_points(3, 800, 5.f, 1);
  check_against_brute_force(s, 1.0f);
}

TEST(FilterExactness, MoreQueriesThanOneOrderingBlock) {
  // 70,000 points at one time: more than the 65,536 queried in one spatially ordered block.
  test::TestSamples s;
  s.scratchee = test::random_soup(40, 4.f, 22);
  s.set_times(1);
  s.points = random_points(1, 70000, 5.f, 6);
  check_against_brute_force(s, 1.0f);
}

TEST(FilterExactness, RandomTerrainMovingRigid) {
  test::TestSamples s;
  s.scratchee = test::random_terrain(24, 8.f, 0.6f, 2);
  s.set_times(5);
  s.transform = [](size_t t) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(0.3 * double(t), -0.2, 0.1 * double(t)));
    m = glm::rotate(m, 0.2 * double(t), glm::normalize(glm::dvec3(1, 2, 3)));
    return glm::scale(m, glm::dvec3(1.5));
  };
  s.points = random_points(5, 600, 6.f, 2);
  for (auto& v : s.points)
    for (auto& p : v) p.z *= 0.4f;
  check_against_brute_force(s, 1.5f);
}

TEST(FilterExactness, ConstantNonUniformScale) {
  // A constant non-uniform scale cancels in M_t * inverse(M_0): the reference-space BVH stays exact.
  test::TestSamples s;
  s.scratchee = test::random_terrain(16, 6.f, 0.5f, 3);
  s.set_times(4);
  s.transform = [](size_t t) {
    glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 0.3 * double(t), glm::dvec3(0, 0, 1));
    return glm::scale(m, glm::dvec3(2.0, 0.5, 1.0));
  };
  s.points = random_points(4, 600, 6.f, 3);
  for (auto& v : s.points)
    for (auto& p : v) p.z *= 0.3f;
  check_against_brute_force(s, 1.0f);
}

TEST(FilterExactness, ChangingNonUniformScaleMeasuresInWorldSpace) {
  // Scale that changes non-uniformly over time: no similarity maps time 0 to time t, so distances
  // must come from world-space geometry, not from a scaled local query.
  test::TestSamples s;
  s.scratchee = test::random_terrain(16, 6.f, 0.5f, 4);
  s.set_times(4);
  s.transform = [](size_t t) {
    return glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 + 0.5 * double(t), 1.0, 0.7));
  };
  s.points = random_points(4, 600, 7.f, 4);
  for (auto& v : s.points)
    for (auto& p : v) p.z *= 0.3f;
  check_against_brute_force(s, 1.0f);
}

TEST(FilterExactness, DeformingScratchee) {
  test::TestSamples s;
  s.scratchee = test::random_terrain(20, 8.f, 0.2f, 5);
  s.rigid = false;
  s.set_times(6);
  const TriMesh base = s.scratchee;
  s.deformed = [base](size_t t) {
    std::vector<glm::vec3> w = base.positions;
    for (auto& p : w) p.z += 0.8f * std::sin(0.7f * p.x + 0.9f * float(t)) + 0.2f * float(t);
    return w;
  };
  s.points = random_points(6, 500, 5.f, 5);
  for (auto& v : s.points)
    for (auto& p : v) p.z = p.z * 0.5f + 0.5f;
  check_against_brute_force(s, 1.2f);
}

TEST(FilterExactness, PointsExactlyAtTheThresholdAreKept) {
  // Plate z = 0 over [0,4]^2; distances below are exact in float arithmetic.
  test::TestSamples s;
  s.scratchee = test::grid_plate(4, 4, 4.f, 4.f);
  s.set_times(1);
  const float t = 0.75f, above = std::nextafter(t, 1.f);
  s.points = {{
      {1.3f, 2.1f, t},                         // 0 face interior: kept
      {1.f, 1.f, t},                           // 1 over a grid vertex: kept
      {2.f, 0.5f, -t},                         // 2 below the face (both sides count here): kept
      {4.f + t, 2.f, 0.f},                     // 3 beyond an edge, in plane: kept
      {4.25f, 4.5f, 0.5f},                     // 4 beyond a corner: 0.0625 + 0.25 + 0.25 = 0.75^2: kept
      {1.3f, 2.1f, above},                     // 5 just beyond: dropped
      {std::nextafter(4.75f, 5.f), 2.f, 0.f},  // 6 just beyond: dropped
      {2.f, 2.f, 0.f},                         // 7 on the surface: kept, distance 0
  }};
  ProximitySettings cfg;
  cfg.threshold = t;
  cfg.side = Side::Both;
  const auto res = proximity::filter_contacts(s, cfg);
  const Contacts& c = *res.contacts;
  ASSERT_EQ(c.size(), 6u);
  const uint32_t ids[] = {0, 1, 2, 3, 4, 7};
  for (size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(c.point_id[k], ids[k]);
    EXPECT_EQ(c.distance[k], k < 5 ? t : 0.f);
  }
  // Outer side: the point below the plate is behind it by exactly 0.75 = penetration: still kept.
  cfg.side = Side::Outer;
  cfg.penetration = t;
  const auto outer = proximity::filter_contacts(s, cfg);
  ASSERT_EQ(outer.contacts->size(), 6u);
  EXPECT_EQ(outer.contacts->distance[2], -t);
  cfg.penetration = std::nextafter(t, 0.f);
  EXPECT_EQ(proximity::filter_contacts(s, cfg).contacts->size(), 5u);
}
