// CandidateScan against brute force: for every texel, the least (squared distance, triangle) over all
// candidates within the radius, each by closest_on_prepared, whatever the scan skipped.
#include "proximity/candidate_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <vector>

using namespace texgraph;
using proximity::CandidateScan;
using proximity::ClosestHit;
using proximity::PreparedTriangle;

namespace {

ClosestHit brute_force(const glm::vec3& x, float radius, const CandidateScan::Candidates& candidates,
                       const std::vector<PreparedTriangle>& prepared) {
  const float limit = radius * (1.f + 1e-5f) + 1e-30f;
  ClosestHit best;
  for (const auto& [dc, tri] : candidates) {
    const proximity::TrianglePoint cp = proximity::closest_on_prepared(x, prepared[tri]);
    const glm::vec3 d = cp.point - x;
    const float d2 = glm::dot(d, d);
    if (!(d2 <= limit * limit)) continue;
    if (d2 < best.distance2 || (d2 == best.distance2 && tri < best.triangle))
      best = {tri, cp.b1, cp.b2, cp.point, d2};
  }
  return best;
}

// A group: `count` triangles near the origin (some duplicated under another index, some slivers), its
// centre at `centre`; the candidates are all of them, sorted by distance to the centre.
struct Group {
  std::vector<PreparedTriangle> prepared;
  CandidateScan::Candidates candidates;
  glm::vec3 centre;
};

Group make_group(std::mt19937& rng, size_t count, float offset) {
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  Group g;
  g.centre = glm::vec3(offset) + 0.3f * glm::vec3(u(rng), u(rng), u(rng));
  for (size_t i = 0; i < count; ++i) {
    const glm::vec3 o = glm::vec3(offset) + glm::vec3(u(rng), u(rng), u(rng) + 1.2f);
    const float s = 0.3f * (1.f + u(rng));
    glm::vec3 a = o + s * glm::vec3(u(rng), u(rng), u(rng)), b = o + s * glm::vec3(u(rng), u(rng), u(rng)),
              c = o + s * glm::vec3(u(rng), u(rng), u(rng));
    if (i % 9 == 4) c = a + 0.5f * (b - a) + 1e-4f * s * glm::vec3(u(rng), u(rng), u(rng));  // sliver
    if (i % 7 == 6 && i > 0) {  // the same triangle as an earlier one: ties go to the lower index
      g.prepared.push_back(g.prepared[i / 2]);
      continue;
    }
    g.prepared.push_back(proximity::prepare_triangle(a, b, c));
  }
  for (uint32_t t = 0; t < g.prepared.size(); ++t) {
    const proximity::TrianglePoint cp = proximity::closest_on_prepared(g.centre, g.prepared[t]);
    g.candidates.push_back({glm::length(cp.point - g.centre), t});
  }
  std::sort(g.candidates.begin(), g.candidates.end());
  return g;
}

}  // namespace

// Texels on an 8 x 8 lattice around the centre (row by row, as the texel groups run), radii from
// "none within reach" to "all": the same triangle, barycentrics and squared distance as brute force.
TEST(CandidateScan, SameAnswerAsBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  size_t found = 0, total = 0;
  for (int k = 0; k < 300; ++k) {
    const float offset = k % 3 == 0 ? 0.f : (k % 3 == 1 ? 10.f : -1000.f);
    const Group g = make_group(rng, 1 + size_t(k) % 40, offset);
    const float radius = std::array<float, 4>{0.3f, 0.9f, 1.6f, 50.f}[size_t(k) % 4];
    const glm::vec3 du = 0.02f * glm::vec3(u(rng), u(rng), 0.1f * u(rng)),
                    dv = 0.02f * glm::vec3(u(rng), u(rng), 0.1f * u(rng));
    CandidateScan scan;
    scan.reset(g.candidates, g.prepared.data(), g.candidates.empty() ? 0 : g.candidates[0].second);
    for (int row = 0; row < 8; ++row)
      for (int col = 0; col < 8; ++col) {
        const glm::vec3 x = g.centre + float(col - 4) * du + float(row - 4) * dv;
        ClosestHit got;
        const bool hit = scan.closest(x, glm::length(x - g.centre), radius, got);
        const ClosestHit want = brute_force(x, radius, g.candidates, g.prepared);
        ++total;
        ASSERT_EQ(hit, want.found()) << k << " " << row << " " << col;
        if (!hit) continue;
        ++found;
        ASSERT_EQ(got.triangle, want.triangle) << k << " " << row << " " << col;
        ASSERT_EQ(std::bit_cast<uint32_t>(got.distance2), std::bit_cast<uint32_t>(want.distance2)) << k;
        ASSERT_EQ(std::bit_cast<uint32_t>(got.b1), std::bit_cast<uint32_t>(want.b1)) << k;
        ASSERT_EQ(std::bit_cast<uint32_t>(got.b2), std::bit_cast<uint32_t>(want.b2)) << k;
      }
  }
  // Both outcomes occur often.
  EXPECT_GT(found, total / 4);
  EXPECT_LT(found, total - total / 8);
}

// A seed that is no candidate, and no candidates at all.
TEST(CandidateScan, AnySeedAndEmptyCandidates) {
  std::mt19937 rng(4);
  const Group g = make_group(rng, 20, 0.f);
  CandidateScan scan;
  scan.reset(g.candidates, g.prepared.data(), 12345);
  ClosestHit got;
  ASSERT_TRUE(scan.closest(g.centre, 0.f, 50.f, got));
  EXPECT_EQ(got.triangle, brute_force(g.centre, 50.f, g.candidates, g.prepared).triangle);
  const CandidateScan::Candidates none;
  scan.reset(none, g.prepared.data(), 0);
  EXPECT_FALSE(scan.closest(g.centre, 0.f, 50.f, got));
}
