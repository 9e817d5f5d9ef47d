#include <gtest/gtest.h>

#include <random>

#include "image/dilate.h"
#include "test_util.h"

using namespace texgraph;
using namespace texgraph::imaging;

TEST(Dilate, FillsWithinRadiusFromTheNearestIslandTexel) {
  // One island texel at (2,2) holding 7 in a 7x7 image of -1: texels with squared distance <= 4 take 7.
  ImageBuffer s(7, 7, 1, -1.f);
  std::vector<uint8_t> in(49, 0);
  s.at(2, 2) = 7.f;
  in[2 * 7 + 2] = 1;
  const ImageBuffer d = dilate(s, in, 2, 1);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 7; ++x) {
      const int d2 = (x - 2) * (x - 2) + (y - 2) * (y - 2);
      EXPECT_EQ(d.at(x, y), d2 <= 4 ? 7.f : -1.f) << x << "," << y;
    }
}

TEST(Dilate, NearestIslandWinsAndTiesGoLeft) {
  // Column 0 holds 1, column 4 holds 2: columns 1 and 2 (tie) take 1, column 3 takes 2.
  ImageBuffer s(5, 3, 2, 0.f);
  std::vector<uint8_t> in(15, 0);
  for (int y = 0; y < 3; ++y) {
    s.at(0, y, 0) = s.at(0, y, 1) = 1.f;
    s.at(4, y, 0) = s.at(4, y, 1) = 2.f;
    in[size_t(y * 5)] = in[size_t(y * 5 + 4)] = 1;
  }
  const ImageBuffer d = dilate(s, in, 10);
  for (int y = 0; y < 3; ++y) {
    EXPECT_EQ(d.at(1, y, 1), 1.f);
    EXPECT_EQ(d.at(2, y, 1), 1.f);
    EXPECT_EQ(d.at(3, y, 0), 2.f);
  }
}

TEST(Dilate, DistanceTransformEqualsBruteForce) {
  std::mt19937 rng(1);
  const int W = 37, H = 29;
  std::vector<uint8_t> in(W * H);
  for (auto& v : in) v = (rng() % 23) == 0;
  const NearestMap m = nearest_inside(in, W, H, 2);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      int64_t best = -1;
      for (int yy = 0; yy < H; ++yy)
        for (int xx = 0; xx < W; ++xx)
          if (in[size_t(yy * W + xx)]) {
            const int64_t d2 = int64_t(x - xx) * (x - xx) + int64_t(y - yy) * (y - yy);
            if (best < 0 || d2 < best) best = d2;
          }
      const size_t i = size_t(y * W + x);
      ASSERT_EQ(m.dist2[i], best) << x << "," << y;
      const int64_t nx = m.index[i] % W, ny = m.index[i] / W;
      ASSERT_TRUE(in[size_t(m.index[i])]);
      ASSERT_EQ((nx - x) * (nx - x) + (ny - y) * (ny - y), best);
    }
}

TEST(Dilate, IslandTexelsUntouchedIncludingPushPull) {
  const int W = 64, H = 48;
  const ImageBuffer s = texgraph::testing::random_image(W, H, 3, 8);
  std::vector<uint8_t> in(W * H, 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      in[size_t(y * W + x)] = ((x - 20) * (x - 20) + (y - 20) * (y - 20) < 100) || (x > 50 && y > 30);
  for (int px : {0, 1, 4}) {
    const ImageBuffer d = dilate(s, in, px, 2);
    float lo = 1e9f, hi = -1e9f;
    for (int i = 0; i < W * H; ++i)
      if (in[size_t(i)])
        for (int c = 0; c < 3; ++c) {
          ASSERT_EQ(d.pixels[size_t(i) * 3 + size_t(c)], s.pixels[size_t(i) * 3 + size_t(c)]);
          lo = std::min(lo, s.pixels[size_t(i) * 3 + size_t(c)]);
          hi = std::max(hi, s.pixels[size_t(i) * 3 + size_t(c)]);
        }
    if (px == 0) {  // push-pull fills everything with values in the islands' range
      for (int i = 0; i < W * H; ++i)
        for (int c = 0; c < 3; ++c) {
          const float v = d.pixels[size_t(i) * 3 + size_t(c)];
          ASSERT_TRUE(v >= lo - 1e-5f && v <= hi + 1e-5f) << i << " " << v;
        }
    }
  }
  EXPECT_EQ(dilate(s, in, 3, 1).pixels, dilate(s, in, 3, 2).pixels);
}
