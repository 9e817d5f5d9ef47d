#include <gtest/gtest.h>

#include <cmath>

#include "image/luminance_contrast.h"
#include "image/material_maps.h"
#include "image/normal_map.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {
double enc(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055; }
}  // namespace

TEST(Bump, LuminanceWeightsAndContrast) {
  // Pure linear red/green/blue = 1 encode to 1, so L is the Rec. 709 weight itself.
  ImageBuffer s(4, 1, 3, 0.f);
  s.at(0, 0, 0) = 1.f;
  s.at(1, 0, 1) = 1.f;
  s.at(2, 0, 2) = 1.f;
  for (int c = 0; c < 3; ++c) s.at(3, 0, c) = 0.2f;  // grey 0.2 linear = 0.48453 encoded
  ImageBuffer d = desaturate_contrast(s, true, LumaSpace::Srgb, 1.f, 0.5f);
  ASSERT_EQ(d.channels, 1);
  EXPECT_FLOAT_EQ(d.at(0, 0), 0.2126f);
  EXPECT_FLOAT_EQ(d.at(1, 0), 0.7152f);
  EXPECT_FLOAT_EQ(d.at(2, 0), 0.0722f);
  EXPECT_NEAR(d.at(3, 0), enc(0.2), 2e-6);
  d = desaturate_contrast(s, true, LumaSpace::Linear, 1.f, 0.5f);
  EXPECT_NEAR(d.at(3, 0), 0.2f, 1e-6);
  // Contrast 2 around 0.5: 0.2126 -> -0.0748 -> clamped 0; 0.7152 -> 0.9304; inverted: 1 - 0.9304.
  d = desaturate_contrast(s, true, LumaSpace::Srgb, 2.f, 0.5f);
  EXPECT_EQ(d.at(0, 0), 0.f);
  EXPECT_NEAR(d.at(1, 0), 0.9304f, 1e-6);
  d = desaturate_contrast(s, true, LumaSpace::Srgb, 2.f, 0.5f, true);
  EXPECT_NEAR(d.at(1, 0), 1.f - 0.9304f, 1e-6);
  // A data image is used as stored whatever the space.
  d = desaturate_contrast(s, false, LumaSpace::Srgb, 1.f, 0.5f);
  EXPECT_NEAR(d.at(3, 0), 0.2f, 1e-6);
}

TEST(Normal, KnownSlopes) {
  // h = 0.01 x: slope 0.01 per texel; strength 10 -> n = normalize(-0.1, 0, 1) = (-0.0995037, 0, 0.9950372),
  // encoded (0.4502481, 0.5, 0.9975186).
  const int W = 9, H = 7;
  ImageBuffer h(W, H, 1);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) h.at(x, y) = 0.01f * x;
  for (NormalMethod m : {NormalMethod::Central, NormalMethod::Sobel}) {
    const ImageBuffer n = normal_from_height(h, 10.f, m, NormalConvention::OpenGL);
    for (int y = 0; y < H; ++y)
      for (int x = 1; x < W - 1; ++x) {
        EXPECT_NEAR(n.at(x, y, 0), 0.4502481f, 1e-6);
        EXPECT_NEAR(n.at(x, y, 1), 0.5f, 1e-6);
        EXPECT_NEAR(n.at(x, y, 2), 0.9975186f, 1e-6);
      }
  }
  // Height rising towards the top of the image (+V): the normal leans to -Y; OpenGL green < 0.5,
  // DirectX green > 0.5.
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) h.at(x, y) = 0.02f * (H - 1 - y);
  const ImageBuffer gl = normal_from_height(h, 5.f, NormalMethod::Central, NormalConvention::OpenGL);
  const ImageBuffer dx = normal_from_height(h, 5.f, NormalMethod::Central, NormalConvention::DirectX);
  EXPECT_NEAR(gl.at(4, 3, 1), 0.4502481f, 1e-6);
  EXPECT_NEAR(dx.at(4, 3, 1), 0.5497519f, 1e-6);
  EXPECT_NEAR(gl.at(4, 3, 0), 0.5f, 1e-6);
  // Flat: straight up.
  const ImageBuffer flat =
      normal_from_height(ImageBuffer(4, 4, 1, 0.3f), 3.f, NormalMethod::Sobel, NormalConvention::OpenGL);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(flat.at(0, 0, c), c == 2 ? 1.f : 0.5f);
}

TEST(MaterialMaps, CoverageAndLerp) {
  ImageBuffer mask(2, 1, 1);
  mask.pixels = {0.f, 0.5f};
  ImageBuffer fg(2, 1, 4, 1.f);
  fg.at(1, 0, 3) = 0.5f;
  const ImageBuffer cov = scratch_coverage(mask, false, 0.2f, &fg);
  EXPECT_EQ(cov.at(0, 0), 0.f);
  EXPECT_FLOAT_EQ(cov.at(1, 0), 0.35f);  // (0.5 + 0.2) * 0.5
  const ImageBuffer r = lerp_by_coverage(cov, 0.6f, 0.2f);
  EXPECT_FLOAT_EQ(r.at(0, 0), 0.6f);
  EXPECT_FLOAT_EQ(r.at(1, 0), 0.6f - 0.4f * 0.35f);
}
