#include <gtest/gtest.h>

#include "image/box_filter.h"
#include "test_util.h"

using namespace texgraph;
using namespace texgraph::imaging;
using texgraph::testing::naive_box;
using texgraph::testing::random_image;

namespace {
const Edge kEdgeModes[] = {Edge::Clamp, Edge::Zero, Edge::Mirror, Edge::Wrap};
}

TEST(BoxFilter, EdgeIndexMatchesEnumeratedPadding) {
  for (int n : {1, 2, 3, 7})
    for (int m = 0; m < 4; ++m)
      for (int i = -25; i < 25 + n; ++i)
        EXPECT_EQ(edge_index(i, n, kEdgeModes[m]), texgraph::testing::ref_index(i, n, m))
            << n << " " << m << " " << i;
}

TEST(BoxFilter, HandWorkedThreeByThree) {
  // 3x1 row [0 3 6], radius 1, window 3x3 (rows repeat vertically with clamp):
  // clamp:  x0 = (0+0+3)/3 = 1, x1 = 3, x2 = (3+6+6)/3 = 5
  // zero:   one row of 3, the rows above/below are zero: x0 = (0+3)/9, x1 = 9/9, x2 = 9/9
  // mirror: same as clamp at radius 1; wrap: x0 = (6+0+3)/3 = 3, x1 = 3, x2 = 3
  ImageBuffer s(3, 1, 1);
  s.pixels = {0.f, 3.f, 6.f};
  auto row = [](const ImageBuffer& b) { return std::vector<float>(b.pixels.begin(), b.pixels.end()); };
  EXPECT_EQ(row(box_filter(s, 1, Edge::Clamp)), (std::vector<float>{1.f, 3.f, 5.f}));
  EXPECT_EQ(row(box_filter(s, 1, Edge::Zero)), (std::vector<float>{float(3.0 / 9), 1.f, 1.f}));
  EXPECT_EQ(row(box_filter(s, 1, Edge::Mirror)), (std::vector<float>{1.f, 3.f, 5.f}));
  EXPECT_EQ(row(box_filter(s, 1, Edge::Wrap)), (std::vector<float>{3.f, 3.f, 3.f}));
}

TEST(BoxFilter, EqualsNaiveReferenceForRadiiAndEdgeModes) {
  for (int channels : {1, 3}) {
    const ImageBuffer f = random_image(13, 9, channels, 11 + channels, false, 0.3f);
    const ImageBuffer ints = random_image(13, 9, channels, 21 + channels, true, 0.5f);
    for (int m = 0; m < 4; ++m)
      for (int r : {1, 2, 3, 5, 8, 20}) {  // 20: window larger than the image
        // Integer counts: sums are exact in double, so the result is bit-identical to the reference.
        EXPECT_EQ(box_filter(ints, r, kEdgeModes[m], 1).pixels, naive_box(ints, r, m).pixels)
            << "ints r=" << r << " edge=" << m << " c=" << channels;
        EXPECT_LE(texgraph::testing::max_rel_diff(box_filter(f, r, kEdgeModes[m], 1), naive_box(f, r, m)),
                  2.5e-7f)
            << "floats r=" << r << " edge=" << m << " c=" << channels;
      }
  }
}

TEST(BoxFilter, EmptyWindowsAreExactlyZero) {
  // Values that do not cancel exactly in floating point (0.1 + 0.2 - 0.1 - 0.2 != 0) must still leave
  // exact zeros behind once the window has passed them.
  ImageBuffer s(200, 150, 1, 0.f);
  s.at(10, 10) = 0.1f;
  s.at(11, 10) = 0.2f;
  s.at(12, 12) = 0.7f;
  s.at(150, 100) = 1e-3f;
  const ImageBuffer d = box_filter(s, 3, Edge::Clamp, 2);
  for (int y = 0; y < 150; ++y)
    for (int x = 0; x < 200; ++x) {
      const bool near1 = x <= 15 && y <= 15, near2 = x >= 147 && x <= 153 && y >= 97 && y <= 103;
      if (!near1 && !near2) {
        ASSERT_EQ(d.at(x, y), 0.f) << x << "," << y;
      }
    }
  EXPECT_GT(d.at(150, 100), 0.f);
}

TEST(BoxFilter, SameBytesForAnyThreadCount) {
  const ImageBuffer f = random_image(301, 517, 2, 5);
  for (int r : {2, 40}) {
    const ImageBuffer a = box_filter(f, r, Edge::Mirror, 1);
    EXPECT_EQ(a.pixels, box_filter(f, r, Edge::Mirror, 2).pixels);
    EXPECT_EQ(a.pixels, box_filter(f, r, Edge::Mirror, 3).pixels);
  }
}

TEST(BoxFilter, IslandAwareNeverBleeds) {
  // Left half island 0 with value 1, right half island 1 with value 0, a column outside islands holding 5.
  const int W = 10, H = 6;
  IslandMap m;
  m.width = W;
  m.height = H;
  m.id.assign(W * H, -1);
  ImageBuffer s(W, H, 1, 0.f);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (x < 4) {
        m.id[size_t(y * W + x)] = 0;
        s.at(x, y) = 1.f;
      } else if (x > 4) {
        m.id[size_t(y * W + x)] = 1;
      } else {
        s.at(x, y) = 5.f;
      }
    }
  for (Edge e : kEdgeModes) {
    const ImageBuffer d = box_filter(s, m, 2, e, 2);
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < 4; ++x) EXPECT_EQ(d.at(x, y), 1.f);
      EXPECT_EQ(d.at(4, y), 5.f);  // outside every island: untouched
      for (int x = 5; x < W; ++x) EXPECT_EQ(d.at(x, y), 0.f);
    }
  }
}

TEST(BoxFilter, IslandAwareEqualsNaiveNormalizedConvolution) {
  const int W = 23, H = 17;
  IslandMap m;
  m.width = W;
  m.height = H;
  m.id.resize(W * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) m.id[size_t(y * W + x)] = (x + 2 * y) % 7 == 0 ? -1 : ((x / 6 + y / 5) % 3);
  const ImageBuffer s = random_image(W, H, 2, 99);
  for (int mode = 0; mode < 4; ++mode)
    for (int r : {1, 4, 30}) {
      EXPECT_LE(texgraph::testing::max_rel_diff(box_filter(s, m, r, kEdgeModes[mode], 2),
                                                naive_box(s, r, mode, &m.id)),
                2.5e-7f)
          << r << " " << mode;
    }
}
