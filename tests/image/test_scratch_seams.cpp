// Strokes laid out on the surface (scratch_surface.h) cross UV seams: a stroke leaving one island goes on
// in the neighbouring island from the same point of the shared edge, in the same direction in the world.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <vector>

#include "image/scratch_pattern.h"
#include "image/scratch_surface.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {

// Two unit squares folded 90 degrees about their shared edge x = 1, z = 0 (0 <= y <= 1): A in the plane
// z = 0 (0 <= x <= 1), B in the plane x = 1 (0 <= z <= 1). Each is its own UV island with its own copy of
// the shared edge's vertices (as glTF splits them): A at u = 0.1 + 0.3 x, v = 0.1 + 0.3 y; B rotated a
// quarter turn, mirrored and at another scale: u = 0.55 + 0.4 y, v = 0.5 + 0.4 z.
struct Folded {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  UvLayout layout;
};

Folded folded() {
  Folded m;
  auto quad = [&](std::array<glm::vec3, 4> p, std::array<glm::vec2, 4> uv, uint32_t island) {
    const uint32_t b = uint32_t(m.positions.size());
    for (int k = 0; k < 4; ++k) {
      m.positions.push_back(p[size_t(k)]);
      m.layout.uv.push_back(uv[size_t(k)]);
    }
    for (glm::uvec3 t : {glm::uvec3(b, b + 1, b + 2), glm::uvec3(b, b + 2, b + 3)}) {
      m.triangles.push_back(t);
      m.layout.triangles.push_back(t);
      m.layout.island.push_back(island);
    }
  };
  quad({glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)},
       {glm::vec2(0.1f, 0.1f), glm::vec2(0.4f, 0.1f), glm::vec2(0.4f, 0.4f), glm::vec2(0.1f, 0.4f)}, 0);
  quad({glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(1, 1, 1), glm::vec3(1, 0, 1)},
       {glm::vec2(0.55f, 0.5f), glm::vec2(0.95f, 0.5f), glm::vec2(0.95f, 0.9f), glm::vec2(0.55f, 0.9f)}, 1);
  return m;
}

constexpr int kN = 1024;

// The analytic inverse of the layout: a pixel of island A (u < 0.5) or B to its world point.
glm::dvec3 world_of(std::array<float, 2> px) {
  const double u = px[0] / kN, v = 1.0 - px[1] / kN;
  if (u < 0.5) return {(u - 0.1) / 0.3, (v - 0.1) / 0.3, 0.0};
  return {1.0, (u - 0.55) / 0.4, (v - 0.5) / 0.4};
}

bool in_a(std::array<float, 2> px) { return px[0] / kN < 0.5; }

// A direction on the fold unfolded flat: (along the edge, across it), A at across < 0 (x - 1), B at
// across > 0 (z), so a straight stroke has one direction on both sides.
glm::dvec2 unfolded(glm::dvec3 from, glm::dvec3 to, bool a) {
  const glm::dvec3 d = to - from;
  return a ? glm::dvec2(d.y, d.x) : glm::dvec2(d.y, d.z);
}

double angle_deg(glm::dvec2 a, glm::dvec2 b) {
  return std::acos(std::clamp(glm::dot(a, b) / (glm::length(a) * glm::length(b)), -1.0, 1.0)) * 180.0 /
         3.14159265358979;
}

ScratchParams straight(const ScratchSurface* surf) {
  ScratchParams p;
  p.width = p.height = kN;
  p.curvature = 0;                  // straight on the surface: a seam crossing must not bend it
  p.length = 0.5;                   // world units: 0.2 .. 0.8, many reach the fold
  p.width_uv = 0.008;               // world units: 2.5 texels on A, 3.3 on B
  p.density = 150;                  // per square world unit: 150 starts on each square
  p.spread = 2 * 3.14159265358979;  // headings all round (pi: any line, but always towards +x)
  p.surface = surf;
  return p;
}

}  // namespace

TEST(ScratchSurface, NeighboursAcrossTheFoldFoundByWorldPositionsAreASeam) {
  const Folded m = folded();
  const ScratchSurface s = make_scratch_surface(m.positions, m.triangles, m.layout, kN, kN);
  ASSERT_EQ(s.triangles.size(), 4u);
  // A's first triangle (0,0,0) (1,0,0) (1,1,0): edge 1 is the fold; B's first triangle has it as edge 0.
  EXPECT_EQ(s.triangles[0].next[1], 2);
  EXPECT_TRUE(s.triangles[0].seam[1]);
  EXPECT_EQ(s.triangles[2].next[0], 0);
  EXPECT_EQ(s.triangles[0].next[2], 1);  // the quad's diagonal: same island, no seam
  EXPECT_FALSE(s.triangles[0].seam[2]);
  EXPECT_EQ(s.triangles[0].next[0], -1);  // y = 0: a border
  EXPECT_NEAR(s.triangles[0].world_per_uv, 1 / 0.3, 1e-5);
  EXPECT_NEAR(s.triangles[3].world_per_uv, 1 / 0.4, 1e-5);
  EXPECT_EQ(locate_triangle(s, {0.3 * kN, (1 - 0.2) * kN}), 0);  // u 0.3, v 0.2: below A's diagonal
  EXPECT_EQ(locate_triangle(s, {0.5 * kN, 0.5 * kN}), -1);       // between the islands
}

TEST(ScratchSurface, AStrokeLeavesOneIslandAndEntersTheOtherAtTheMatchingPoint) {
  const Folded m = folded();
  const ScratchSurface s = make_scratch_surface(m.positions, m.triangles, m.layout, kN, kN);
  const ScratchParams p = straight(&s);
  const std::vector<StrokePath> paths = scratch_stroke_paths(p);
  const ScratchImages img = scratch_pattern(p, nullptr, 1);
  const double texel_b = 1.0 / (0.4 * kN);  // world size of a texel on B, the finer island
  int crossings[2] = {0, 0};                // A -> B, B -> A
  double worst_gap = 0, worst_turn = 0;
  for (const StrokePath& st : paths) {
    size_t piece = 0;  // first point of the current piece
    for (size_t k = 1; k < st.points.size(); ++k) {
      const bool gap = std::find(st.gaps.begin(), st.gaps.end(), k) != st.gaps.end();
      const auto a = st.points[k - 1], b = st.points[k];
      if (!gap) {
        // A line is drawn only within one island: never across the gutter between them.
        ASSERT_EQ(in_a(a), in_a(b)) << "a line from island to island";
        continue;
      }
      ASSERT_NE(in_a(a), in_a(b)) << "a gap within one island";
      const glm::dvec3 exit = world_of(a), entry = world_of(b);
      // Both on the fold (x = 1, z = 0) and at the same point of it.
      EXPECT_NEAR(exit.x, 1.0, texel_b);
      EXPECT_NEAR(exit.z, 0.0, texel_b);
      EXPECT_NEAR(entry.x, 1.0, texel_b);
      EXPECT_NEAR(entry.z, 0.0, texel_b);
      worst_gap = std::max(worst_gap, glm::length(exit - entry) / texel_b);
      ++crossings[in_a(a) ? 0 : 1];
      // The same direction to the edge on both sides (the stroke is straight on the unfolded surface):
      // the piece before, from its first point to the exit, and the piece after, from the entry on.
      size_t end = k + 1;
      while (end < st.points.size() && std::find(st.gaps.begin(), st.gaps.end(), end) == st.gaps.end()) ++end;
      const glm::dvec3 before = world_of(st.points[piece]), after = world_of(st.points[end - 1]);
      if (glm::length(exit - before) > 3 * texel_b && glm::length(after - entry) > 3 * texel_b) {
        const glm::dvec2 in_dir = unfolded(before, exit, in_a(a));
        const glm::dvec2 out_dir = unfolded(entry, after, in_a(b));
        worst_turn = std::max(worst_turn, angle_deg(in_dir, out_dir));
      }
      // Drawn on both sides of the seam: the texels half a texel inside each island at the crossing.
      auto alpha_at = [&](std::array<float, 2> px, std::array<float, 2> towards) {
        const float dx = towards[0] - px[0], dy = towards[1] - px[1], n = std::hypot(dx, dy);
        const int x = int(px[0] + 0.5f * dx / std::max(n, 1e-6f)),
                  y = int(px[1] + 0.5f * dy / std::max(n, 1e-6f));
        return img.color.at(x, y, 3);
      };
      EXPECT_GT(alpha_at(a, st.points[piece]), 0.f);
      if (end > k + 1) {
        EXPECT_GT(alpha_at(b, st.points[k + 1]), 0.f);
      }
      piece = k;
    }
  }
  std::printf(
      "seam crossings A->B %d, B->A %d; largest exit-to-entry distance %.2e texels, largest turn "
      "at the seam %.3f deg\n",
      crossings[0], crossings[1], worst_gap, worst_turn);
  EXPECT_GE(crossings[0], 5);
  EXPECT_GE(crossings[1], 5);
  EXPECT_LT(worst_gap, 1.0);  // within a texel (it is the same point up to rounding)
  EXPECT_LT(worst_turn, 1.0);
}

TEST(ScratchSurface, StrokesKeepTheirWorldLengthAcrossTheSeam) {
  const Folded m = folded();
  const ScratchSurface s = make_scratch_surface(m.positions, m.triangles, m.layout, kN, kN);
  ScratchParams p = straight(&s);
  p.length = 0.3;  // 0.12 .. 0.48: none reaches a border other than the fold from far away
  double longest = 0;
  for (const StrokePath& st : scratch_stroke_paths(p)) {
    double len = 0;
    for (size_t k = 1; k < st.points.size(); ++k)
      if (std::find(st.gaps.begin(), st.gaps.end(), k) == st.gaps.end())
        len += glm::length(world_of(st.points[k]) - world_of(st.points[k - 1]));
    longest = std::max(longest, len);
  }
  // Never longer than 1.6 x the mean (plus a step's rounding), whether or not it crossed.
  EXPECT_LE(longest, 1.6 * 0.3 + 2.0 / (0.3 * kN));
  EXPECT_GT(longest, 0.4 * 0.3);
}

TEST(ScratchSurface, TheSameImagesForAnyThreadCount) {
  const Folded m = folded();
  const ScratchSurface s = make_scratch_surface(m.positions, m.triangles, m.layout, 256, 256);
  ScratchParams p = straight(&s);
  p.width = p.height = 256;
  const ScratchImages one = scratch_pattern(p, nullptr, 1), two = scratch_pattern(p, nullptr, 2);
  EXPECT_EQ(one.color.pixels, two.color.pixels);
  EXPECT_EQ(one.height.pixels, two.height.pixels);
  p.width = 512;  // the surface was made at 256 x 256
  EXPECT_THROW(scratch_pattern(p), std::invalid_argument);
}
