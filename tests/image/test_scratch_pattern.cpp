#include <gtest/gtest.h>

#include <cmath>

#include "image/builtin_textures.h"
#include "image/scratch_pattern.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {
ScratchParams small(int n) {
  ScratchParams p;
  p.width = p.height = n;
  return p;
}
// Mean absolute difference between horizontal (dx=1) and vertical (dy=1) neighbours of channel c.
std::pair<double, double> neighbour_diffs(const ImageBuffer& b, int c) {
  double h = 0, v = 0;
  for (int y = 0; y + 1 < b.height; ++y)
    for (int x = 0; x + 1 < b.width; ++x) {
      h += std::abs(b.at(x + 1, y, c) - b.at(x, y, c));
      v += std::abs(b.at(x, y + 1, c) - b.at(x, y, c));
    }
  return {h, v};
}
}  // namespace

TEST(ScratchPattern, DeterministicBoundedAndSeeded) {
  const ScratchImages a = scratch_pattern(small(160), nullptr, 1),
                      b = scratch_pattern(small(160), nullptr, 2);
  EXPECT_EQ(a.color.pixels, b.color.pixels);
  EXPECT_EQ(a.height.pixels, b.height.pixels);
  ASSERT_EQ(a.color.channels, 4);
  double covered = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) {
      const float al = a.color.at(x, y, 3), h = a.height.at(x, y);
      ASSERT_TRUE(al >= 0.f && al <= 1.f);
      ASSERT_TRUE(h >= 0.f && h <= 1.f);
      if (al > 0.f) {
        covered += 1;
        EXPECT_LT(h, 1.f);  // where there is a stroke there is a groove
      }
    }
  const double frac = covered / (160.0 * 160.0);
  EXPECT_GT(frac, 0.05);
  EXPECT_LT(frac, 0.9);
  ScratchParams other = small(160);
  other.seed = 2;
  EXPECT_NE(scratch_pattern(other).color.pixels, a.color.pixels);
  other = small(160);
  other.density = 0;
  for (float v : scratch_pattern(other).height.pixels) ASSERT_EQ(v, 1.f);
}

TEST(ScratchPattern, StrokesFollowTheDirectionMap) {
  // A direction map saying "horizontal everywhere" (cos 2t = 1, sin 2t = 0): strokes run along rows, so the
  // coverage changes much less between horizontal neighbours than between vertical ones. Vertical (t = 90
  // degrees: cos 2t = -1) gives the opposite.
  ScratchParams p = small(200);
  p.curvature = 0;
  ImageBuffer horiz(50, 50, 2, 0.f), vert(50, 50, 2, 0.f);
  for (size_t i = 0; i < horiz.pixels.size(); i += 2) {
    horiz.pixels[i] = 1.f;
    vert.pixels[i] = -1.f;
  }
  const auto [hh, hv] = neighbour_diffs(scratch_pattern(p, &horiz).color, 3);
  EXPECT_LT(hh * 2.0, hv);
  const auto [vh, vv] = neighbour_diffs(scratch_pattern(p, &vert).color, 3);
  EXPECT_LT(vv * 2.0, vh);
}

TEST(BuiltinTextures, BluePaintedMetalAndErrors) {
  const Image blue = builtin_texture("blue", 8, 4);
  EXPECT_EQ(blue.role, ImageRole::Color);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(blue.first().at(x, y, 0), 0.f);
      EXPECT_EQ(blue.first().at(x, y, 2), 1.f);
    }
  const ImageBuffer pm = painted_metal(256, 256, 7, 2);
  EXPECT_EQ(pm.pixels, painted_metal(256, 256, 7, 1).pixels);
  double mean[3] = {0, 0, 0}, var = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x)
      for (int c = 0; c < 3; ++c) mean[c] += pm.at(x, y, c) / 65536.0;
  EXPECT_GT(mean[2], mean[0]);  // blue-grey paint
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) var += std::pow(pm.at(x, y, 2) - mean[2], 2) / 65536.0;
  EXPECT_GT(std::sqrt(var), 0.003);  // not flat
  // Tileable: the seam between the last and first column is no bigger than an ordinary neighbour step.
  double seam = 0, step = 0;
  for (int y = 0; y < 256; ++y) {
    seam += std::abs(pm.at(255, y, 2) - pm.at(0, y, 2));
    step += std::abs(pm.at(128, y, 2) - pm.at(127, y, 2));
  }
  EXPECT_LT(seam, 3 * step + 1e-3);
  EXPECT_THROW(builtin_texture("nope", 4, 4), std::invalid_argument);
  EXPECT_EQ(builtin_texture("procedural", 64, 32).first().channels, 4);
}
