// Procedural scratches sized in the world (texel_density.h) and grooves as deep as the contacts
// (contact_depth.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "image/contact_depth.h"
#include "image/scratch_pattern.h"
#include "image/texel_density.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {

// Two unit squares in the world (z = 0 and z = 5), each its own UV island: A at UV [0.05, 0.30]^2
// (0.25 UV per world unit: 4 world units per UV unit), B at [0.45, 0.95]^2 (2 per UV unit), so B is A
// scaled 2x in UV.
struct TwoIslands {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  UvLayout layout;
};

TwoIslands two_islands() {
  TwoIslands m;
  auto square = [&](float z, float u0, float side, uint32_t island) {
    const uint32_t b = uint32_t(m.positions.size());
    for (int k = 0; k < 4; ++k) {
      const float x = float(k & 1), y = float(k >> 1);
      m.positions.push_back({x, y, z});
      m.layout.uv.push_back({u0 + side * x, u0 + side * y});
    }
    for (glm::uvec3 t : {glm::uvec3(b, b + 1, b + 3), glm::uvec3(b, b + 3, b + 2)}) {
      m.triangles.push_back(t);
      m.layout.triangles.push_back(t);
      m.layout.island.push_back(island);
    }
  };
  square(0.f, 0.05f, 0.25f, 0);
  square(5.f, 0.45f, 0.5f, 1);
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Per island (0 = A, 1 = B, by the stroke's first point; strokes starting outside both are left out):
// the strokes' world lengths.
std::array<std::vector<double>, 2> world_lengths(const std::vector<StrokePath>& paths, int n) {
  std::array<std::vector<double>, 2> out;
  for (const StrokePath& s : paths) {
    const double u = s.points[0][0] / n, v = 1.0 - s.points[0][1] / n;
    auto in = [&](double lo, double hi) { return u >= lo && u < hi && v >= lo && v < hi; };
    const int island = in(0.05, 0.30) ? 0 : in(0.45, 0.95) ? 1 : -1;
    if (island < 0) continue;
    const double world_per_uv = island == 0 ? 4.0 : 2.0;
    double len = 0;
    for (size_t k = 1; k < s.points.size(); ++k)
      len += std::hypot(s.points[k][0] - s.points[k - 1][0], s.points[k][1] - s.points[k - 1][1]);
    out[size_t(island)].push_back(len / n * world_per_uv);  // pixels per UV unit = n
  }
  return out;
}

}  // namespace

TEST(TexelDensity, EachIslandGetsItsWorldLengthPerUvLength) {
  const TwoIslands m = two_islands();
  const std::vector<double> s = island_world_per_uv(m.positions, m.triangles, m.layout);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0], 4.0, 1e-5);  // 1 world unit over 0.25 UV
  EXPECT_NEAR(s[1], 2.0, 1e-5);  // 1 over 0.5
  const ImageBuffer map = world_per_uv_map(m.positions, m.triangles, m.layout, 100, 100);
  // Texel (x, y) centre: u = (x + 0.5) / 100, v = 1 - (y + 0.5) / 100.
  EXPECT_FLOAT_EQ(map.at(17, 82), 4.f);  // u 0.175, v 0.175: inside A
  EXPECT_FLOAT_EQ(map.at(70, 30), 2.f);  // u 0.705, v 0.695: inside B
  EXPECT_FLOAT_EQ(map.at(40, 60), 0.f);  // between them
  EXPECT_FLOAT_EQ(map.at(2, 2), 0.f);
  UvLayout short_layout = m.layout;
  short_layout.triangles.pop_back();
  EXPECT_THROW(island_world_per_uv(m.positions, m.triangles, short_layout), std::invalid_argument);
}

TEST(ScratchWorld, StrokesKeepTheirWorldLengthAndDensityOnIslandsOfAnyTexelDensity) {
  const int n = 1024;
  const TwoIslands m = two_islands();
  const ImageBuffer scale = world_per_uv_map(m.positions, m.triangles, m.layout, n, n);
  ScratchParams p;
  p.width = p.height = n;
  p.curvature = 0;
  p.length = 0.08;     // world units
  p.width_uv = 0.004;  // world units
  p.density = 1500;    // strokes per square world unit
  p.world_per_uv = &scale;
  const auto world = world_lengths(scratch_stroke_paths(p), n);
  // Both islands are one square world unit: 1500 strokes each (binomial sd about 39; a start right at
  // an island edge that steps off at once has fewer than 2 points and is dropped, a few percent).
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(double(world[size_t(i)].size()), 1500.0, 150.0) << "island " << i;
    // Lengths are 0.4x..1.6x of 0.08 (median 0.08) and end at the island's border: never longer than
    // 1.6 x 0.08 plus a step, the median a little below 0.08 (about one stroke in eight is cut).
    EXPECT_LE(*std::max_element(world[size_t(i)].begin(), world[size_t(i)].end()), 0.128 * 1.02 + 4.0 / n);
    EXPECT_GT(median(world[size_t(i)]), 0.08 * 0.85) << "island " << i;
    EXPECT_LT(median(world[size_t(i)]), 0.08 * 1.03) << "island " << i;
  }
  EXPECT_NEAR(median(world[0]) / median(world[1]), 1.0, 0.08);
  std::printf("world units: strokes %zu / %zu, median world length %.4f / %.4f\n", world[0].size(),
              world[1].size(), median(world[0]), median(world[1]));

  // UV units (the control): the same UV length on both, so B's strokes are half as long in the world,
  // and the same strokes per UV area, so A (a quarter of B's UV area) gets a quarter of B's count.
  ScratchParams uv = p;
  uv.world_per_uv = nullptr;
  uv.length = 0.02;  // 0.08 world units on A
  uv.width_uv = 0.001;
  uv.density = 24000;  // 1500 on A's 0.0625 UV area, 6000 on B's 0.25
  const auto in_uv = world_lengths(scratch_stroke_paths(uv), n);
  const double ratio = median(in_uv[0]) / median(in_uv[1]);
  std::printf("uv units: strokes %zu / %zu, median world length %.4f / %.4f\n", in_uv[0].size(),
              in_uv[1].size(), median(in_uv[0]), median(in_uv[1]));
  EXPECT_GT(ratio, 1.8);
  EXPECT_LT(ratio, 2.2);
  EXPECT_NEAR(double(in_uv[1].size()) / double(in_uv[0].size()), 4.0, 0.5);
}

TEST(ScratchWorld, TooManyCandidateStrokesIsAnErrorNotAnAllocation) {
  ImageBuffer scale(64, 64, 1, 1e4f);  // 10^4 world units per UV unit
  ScratchParams p;
  p.width = p.height = 64;
  p.density = 1;  // per square world unit: 10^8 candidates per UV area
  p.world_per_uv = &scale;
  EXPECT_THROW(scratch_stroke_paths(p), std::invalid_argument);
}

TEST(ContactDepth, MeanDepthOverCountNormalisedByItsPercentile) {
  // Left half: 10 contacts per texel, depth 0.1 each; right half: 1 contact of depth 0.9.
  const int n = 64;
  ImageBuffer sum(n, n, 1), count(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      count.at(x, y) = x < n / 2 ? 10.f : 1.f;
      sum.at(x, y) = x < n / 2 ? 1.f : 0.9f;
    }
  const ImageBuffer d = contact_depth_map(sum, count, 2);
  // Mean depths 0.1 and 0.9; the 99.5th percentile is 0.9: 1/9 and 1 (away from the filter's reach).
  EXPECT_NEAR(d.at(10, 10), 0.1f / 0.9f, 1e-5);
  EXPECT_NEAR(d.at(50, 10), 1.f, 1e-5);
  ImageBuffer none(n, n, 1);
  for (float v : contact_depth_map(none, none, 2).pixels) ASSERT_EQ(v, 0.f);
  EXPECT_THROW(contact_depth_map(sum, ImageBuffer(n, n + 1, 1), 2), std::invalid_argument);
}

TEST(ScratchWorld, GroovesAsDeepAsTheContactsWhereDensityAndDepthDisagree) {
  // Left half: heavily brushed (wear 1) but shallow (depth 1/9); right: lightly (wear 0.1) but deep
  // (depth 1). Deepest groove = depth x 1 (the strongest stroke) x (0.35 + 0.65 d) at its centre:
  // left 0.35 + 0.65/9 = 0.422, right 1; with the wear instead (the control), left 1, right 0.415. The
  // centre texel holds the V's mean over its width, 1 - 1/(4 hw): above 0.89 for hw >= 2.4 px.
  const int n = 256;
  ImageBuffer wear(n, n, 1), depth(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      wear.at(x, y) = x < n / 2 ? 1.f : 0.1f;
      depth.at(x, y) = x < n / 2 ? 1.f / 9.f : 1.f;
    }
  ScratchParams p;
  p.width = p.height = n;
  p.density = 3000;
  p.depth = 1.0;
  p.width_uv = 0.02;  // 2.4 px half width at the least
  p.length = 0.04;    // at most 0.064 UV: a stroke from the inner regions stays in its half
  auto deepest = [&](const ImageBuffer& h, int x0, int x1, int& covered) {
    float d = 0.f;
    covered = 0;
    for (int y = 0; y < n; ++y)
      for (int x = x0; x < x1; ++x) {
        d = std::max(d, 1.f - h.at(x, y));
        covered += h.at(x, y) < 1.f;
      }
    return d;
  };
  int left_cov = 0, right_cov = 0;
  p.contact_depth = &depth;
  const ScratchImages with = scratch_pattern(p, nullptr, 0, {&wear, false});
  const float left = deepest(with.height, n / 10, 4 * n / 10, left_cov);
  const float right = deepest(with.height, 6 * n / 10, 9 * n / 10, right_cov);
  EXPECT_LE(left, 0.43f);
  EXPECT_GT(left, 0.35f);
  EXPECT_GT(right, 0.85f);
  EXPECT_GT(left_cov, 3 * right_cov);  // still far more scratches where the wear is high

  p.contact_depth = nullptr;
  const ScratchImages without = scratch_pattern(p, nullptr, 0, {&wear, false});
  EXPECT_GT(deepest(without.height, n / 10, 4 * n / 10, left_cov), 0.85f);
  EXPECT_LE(deepest(without.height, 6 * n / 10, 9 * n / 10, right_cov), 0.42f);
}
