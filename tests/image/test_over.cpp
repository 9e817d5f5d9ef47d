#include <gtest/gtest.h>

#include <cmath>

#include "image/over.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {
double dec(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }
ImageBuffer solid(int w, int h, std::initializer_list<float> px) {
  ImageBuffer b(w, h, int(px.size()));
  for (size_t i = 0; i < b.pixels.size(); ++i) b.pixels[i] = *(px.begin() + i % px.size());
  return b;
}
}  // namespace

TEST(Over, ThesisBlendPixelByPixel) {
  // Scratches 0.8 grey, base (0.1, 0.2, 0.5), padding 0.2. Heat map texels (display values):
  //  0: empty (0,0,0,0)           -> alpha 0               -> base
  //  1: red 0.5, green 0.5        -> alpha 0.5 + 0.2 = 0.7 -> 0.8*0.7 + base*0.3
  //  2: red 0.9, green 0.1        -> alpha min(1.1, 1) = 1 -> scratches
  //  3: red 0, green 1 (t = 0+)   -> alpha 0 + 0.2 = 0.2  -> 0.8*0.2 + base*0.8
  //  4: red 0.3 but alpha 0       -> empty                 -> base
  const ImageBuffer fg = solid(5, 1, {0.8f, 0.8f, 0.8f});
  const ImageBuffer bg = solid(5, 1, {0.1f, 0.2f, 0.5f});
  ImageBuffer mask(5, 1, 4, 0.f);
  auto set = [&](int x, double r, double g, float a) {
    mask.at(x, 0, 0) = float(dec(r));
    mask.at(x, 0, 1) = float(dec(g));
    mask.at(x, 0, 3) = a;
  };
  set(1, 0.5, 0.5, 1);
  set(2, 0.9, 0.1, 1);
  set(3, 0.0, 1.0, 1);
  set(4, 0.3, 0.7, 0);
  const ImageBuffer o = over_masked(fg, bg, mask, true, 0.2f, 1);
  ASSERT_EQ(o.channels, 3);  // opaque base: opaque result
  const float base[3] = {0.1f, 0.2f, 0.5f};
  const float alpha[5] = {0.f, 0.7f, 1.f, 0.2f, 0.f};
  for (int x = 0; x < 5; ++x)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(o.at(x, 0, c), 0.8f * alpha[x] + base[c] * (1 - alpha[x]), 2e-6f) << x << c;
  // Over the opaque base the result is the thesis formula itself, evaluated with the blend's alpha.
  for (int x = 0; x < 5; ++x) {
    const float a = scratch_alpha(&mask.at(x, 0, 0), 4, true, 0.2f);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(o.at(x, 0, c), 0.8f * a + base[c] * (1.f - a)) << x << c;
  }
  EXPECT_NEAR(scratch_alpha(&mask.at(1, 0, 0), 4, true, 0.2f), 0.7f, 1e-6f);
  // A data mask (1 channel) is used as red directly; <= 0 is empty.
  const float d1 = 0.25f, d0 = 0.f;
  EXPECT_FLOAT_EQ(scratch_alpha(&d1, 1, false, 0.2f), 0.45f);
  EXPECT_EQ(scratch_alpha(&d0, 1, false, 0.2f), 0.f);
}

TEST(Over, ScratchAlphaIsScaledByTheScratchImagesOwnAlpha) {
  const ImageBuffer fg = solid(1, 1, {1.f, 1.f, 1.f, 0.5f});
  const ImageBuffer bg = solid(1, 1, {0.f, 0.f, 0.f});
  ImageBuffer mask = solid(1, 1, {1.f, 0.f, 0.f, 1.f});  // red 1 -> alpha 1
  const ImageBuffer o = over_masked(fg, bg, mask, true, 0.2f);
  EXPECT_FLOAT_EQ(o.at(0, 0, 0), 0.5f);
}

TEST(Over, StraightAndPremultipliedAgree) {
  // Straight: red at alpha 0.5 over blue at alpha 0.5: a_o = 0.5 + 0.5 * 0.5 = 0.75,
  // C = (1 * 0.5 + 0) / 0.75 = 2/3 red and (0 + 1 * 0.25) / 0.75 = 1/3 blue.
  const ImageBuffer f = solid(2, 2, {1.f, 0.f, 0.f, 0.5f}), b = solid(2, 2, {0.f, 0.f, 1.f, 0.5f});
  const ImageBuffer s = over(f, b, AlphaMode::Straight, 1);
  EXPECT_FLOAT_EQ(s.at(1, 1, 0), 2.f / 3.f);
  EXPECT_FLOAT_EQ(s.at(1, 1, 1), 0.f);
  EXPECT_FLOAT_EQ(s.at(1, 1, 2), 1.f / 3.f);
  EXPECT_FLOAT_EQ(s.at(1, 1, 3), 0.75f);
  // The same colours premultiplied give the straight result times a_o.
  const ImageBuffer fp = solid(2, 2, {0.5f, 0.f, 0.f, 0.5f}), bp = solid(2, 2, {0.f, 0.f, 0.5f, 0.5f});
  const ImageBuffer p = over(fp, bp, AlphaMode::Premultiplied, 1);
  EXPECT_FLOAT_EQ(p.at(0, 0, 0), 0.5f);
  EXPECT_FLOAT_EQ(p.at(0, 0, 2), 0.25f);
  EXPECT_FLOAT_EQ(p.at(0, 0, 3), 0.75f);
  // Fully transparent over transparent: 0, not NaN.
  const ImageBuffer z =
      over(solid(1, 1, {1.f, 1.f, 1.f, 0.f}), solid(1, 1, {1.f, 1.f, 1.f, 0.f}), AlphaMode::Straight);
  EXPECT_EQ(z.at(0, 0, 0), 0.f);
  EXPECT_EQ(z.at(0, 0, 3), 0.f);
}

TEST(Over, GreyBroadcastsAndSizesMustMatch) {
  const ImageBuffer g = solid(2, 1, {0.25f, 1.f});  // grey + alpha, opaque
  const ImageBuffer b = solid(2, 1, {0.f, 0.5f, 1.f});
  const ImageBuffer o = over(g, b, AlphaMode::Straight);
  ASSERT_EQ(o.channels, 3);
  EXPECT_EQ(o.at(0, 0, 0), 0.25f);
  EXPECT_EQ(o.at(0, 0, 2), 0.25f);
  EXPECT_THROW(over(solid(3, 1, {1.f}), b, AlphaMode::Straight), std::invalid_argument);
  EXPECT_THROW(over_masked(b, b, solid(1, 1, {1.f}), false, 0.2f), std::invalid_argument);
}
