#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "image/histogram.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {

Contacts make(std::initializer_list<glm::vec2> uvs) {
  Contacts c;
  c.resize(uvs.size());
  size_t i = 0;
  for (glm::vec2 uv : uvs) c.uv[i++] = uv;
  return c;
}

HistogramParams params(int w, int h, Splat s = Splat::Nearest) {
  HistogramParams p;
  p.width = w;
  p.height = h;
  p.splat = s;
  return p;
}

// Sum of all texels of the first tile.
double total(const ImageBuffer& b) {
  double t = 0;
  for (float v : b.pixels) t += v;
  return t;
}

}  // namespace

TEST(Histogram, ContactAtKnownUvLandsOnKnownTexel) {
  // 4x4: texel (x,y) has centre ((x+0.5)/4, 1-(y+0.5)/4). (0.125, 0.875) is the centre of (0,0), the
  // top-left; (0.625, 0.125) is the centre of (2,3), bottom row.
  const auto r = histogram(make({{0.125f, 0.875f}, {0.625f, 0.125f}, {0.625f, 0.125f}}), params(4, 4));
  ASSERT_EQ(r.image.size(), 1u);
  const ImageBuffer& b = r.image[0].buffer;
  EXPECT_EQ(r.image[0].udim, 1001);
  EXPECT_EQ(b.at(0, 0), 1.f);
  EXPECT_EQ(b.at(2, 3), 2.f);
  EXPECT_EQ(total(b), 3.0);
}

TEST(Histogram, TexelBoundariesFollowTheConvention) {
  // u = 1/4 starts texel 1 (u in [x/W, (x+1)/W)); the float just below belongs to texel 0.
  // v = 3/4 = 1 - 1/4 is the bottom edge of row 0 (v in [1-(y+1)/H, 1-y/H)), so it is in row 0;
  // just below 3/4 is row 1.
  const float below_quarter = std::nextafter(0.25f, 0.f), below_3q = std::nextafter(0.75f, 0.f);
  const auto r =
      histogram(make({{0.25f, 0.75f}, {below_quarter, 0.75f}, {0.25f, below_3q}, {0.f, 0.f}}), params(4, 4));
  const ImageBuffer& b = r.image[0].buffer;
  EXPECT_EQ(b.at(1, 0), 1.f);
  EXPECT_EQ(b.at(0, 0), 1.f);
  EXPECT_EQ(b.at(1, 1), 1.f);
  EXPECT_EQ(b.at(0, 3), 1.f);  // (0, 0) is the bottom-left corner: column 0, bottom row
  EXPECT_EQ(total(b), 4.0);
}

TEST(Histogram, TileBordersAndUdims) {
  // u = 1 starts tile 1002 (column 0); v = 1 starts tile 1011 (bottom row, v_local = 0);
  // (2.5, 1.5) is in tile 1001 + 2 + 10 = 1013 at its centre texels.
  const float below_one = std::nextafter(1.f, 0.f);
  const auto r = histogram(make({{1.f, 0.5f}, {below_one, 0.5f}, {0.5f, 1.f}, {2.5f, 1.5f}}), params(4, 4));
  ASSERT_EQ(r.image.size(), 4u);
  EXPECT_EQ(r.image[0].udim, 1001);
  EXPECT_EQ(r.image[1].udim, 1002);
  EXPECT_EQ(r.image[2].udim, 1011);
  EXPECT_EQ(r.image[3].udim, 1013);
  EXPECT_EQ(r.image[0].buffer.at(3, 1),
            1.f);  // u just below 1: last column; v = 0.5 -> row 1 (v in [0.5, 0.75))
  EXPECT_EQ(r.image[1].buffer.at(0, 1), 1.f);
  EXPECT_EQ(r.image[2].buffer.at(2, 3), 1.f);
  EXPECT_EQ(r.image[3].buffer.at(2, 1), 1.f);
  for (const auto& t : r.image) EXPECT_EQ(total(t.buffer), 1.0) << t.udim;
}

TEST(Histogram, AlwaysHasTile1001AndDropsOutOfRange) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto r =
      histogram(make({{1.5f, 0.5f}, {-0.1f, 0.5f}, {0.5f, -0.5f}, {nan, 0.5f}, {10.5f, 0.5f}}), params(2, 2));
  ASSERT_EQ(r.image.size(), 2u);
  EXPECT_EQ(r.image[0].udim, 1001);
  EXPECT_EQ(total(r.image[0].buffer), 0.0);
  EXPECT_EQ(r.image[1].udim, 1002);
  EXPECT_EQ(r.dropped, 4u);
  const auto empty = histogram(Contacts{}, params(3, 2));
  ASSERT_EQ(empty.image.size(), 1u);
  EXPECT_EQ(empty.image[0].udim, 1001);
  EXPECT_EQ(empty.image[0].buffer.width, 3);
  EXPECT_EQ(empty.image[0].buffer.height, 2);
}

TEST(Histogram, WeightsDepthAndWear) {
  Contacts c = make({{0.1f, 0.9f}, {0.1f, 0.9f}, {0.9f, 0.1f}});
  c.depth = {0.5f, 0.25f, 2.f};
  c.wear = {1.f, 3.f, 0.125f};
  auto p = params(2, 2);
  p.weight = HistWeight::Depth;
  auto r = histogram(c, p);
  EXPECT_EQ(r.image[0].buffer.at(0, 0), 0.75f);
  EXPECT_EQ(r.image[0].buffer.at(1, 1), 2.f);
  p.weight = HistWeight::Wear;
  r = histogram(c, p);
  EXPECT_EQ(r.image[0].buffer.at(0, 0), 4.f);
  EXPECT_EQ(r.image[0].buffer.at(1, 1), 0.125f);
  c.wear.clear();
  EXPECT_THROW(histogram(c, p), std::invalid_argument);
}

TEST(Histogram, BilinearSplitsBetweenTexelCentres) {
  // (0.5, 0.5) on 4x4 is the corner shared by texels (1,1), (2,1), (1,2), (2,2): a quarter each.
  auto r = histogram(make({{0.5f, 0.5f}}), params(4, 4, Splat::Bilinear));
  const ImageBuffer& b = r.image[0].buffer;
  EXPECT_EQ(b.at(1, 1), 0.25f);
  EXPECT_EQ(b.at(2, 1), 0.25f);
  EXPECT_EQ(b.at(1, 2), 0.25f);
  EXPECT_EQ(b.at(2, 2), 0.25f);
  // At a texel centre, the texel gets everything.
  r = histogram(make({{0.375f, 0.625f}}), params(4, 4, Splat::Bilinear));
  EXPECT_EQ(r.image[0].buffer.at(1, 1), 1.f);
  EXPECT_EQ(total(r.image[0].buffer), 1.0);
  // A quarter texel right of centre (1,1): 3/4 stays, 1/4 goes to (2,1).
  r = histogram(make({{0.4375f, 0.625f}}), params(4, 4, Splat::Bilinear));
  EXPECT_EQ(r.image[0].buffer.at(1, 1), 0.75f);
  EXPECT_EQ(r.image[0].buffer.at(2, 1), 0.25f);
  // Near the border the outside share is clamped onto the border texel: weight is conserved.
  r = histogram(make({{0.01f, 0.99f}}), params(4, 4, Splat::Bilinear));
  EXPECT_FLOAT_EQ(r.image[0].buffer.at(0, 0), 1.f);
}

TEST(Histogram, SegmentSpreadsAlongTheStroke) {
  // Horizontal stroke from the centre of (0,0) to the centre of (3,0): 3 texels long, so the end texels
  // get 0.5/3 and the two middle ones 1/3 of the weight.
  Contacts c = make({{0.125f, 0.875f}, {0.875f, 0.875f}});
  c.previous = {-1, 0};
  auto r = histogram(c, params(4, 4, Splat::Segment));
  const ImageBuffer& b = r.image[0].buffer;
  EXPECT_FLOAT_EQ(b.at(0, 0), 1.f + 1.f / 6.f);  // contact 0 has no predecessor: nearest
  EXPECT_FLOAT_EQ(b.at(1, 0), 1.f / 3.f);
  EXPECT_FLOAT_EQ(b.at(2, 0), 1.f / 3.f);
  EXPECT_FLOAT_EQ(b.at(3, 0), 1.f / 6.f);
  EXPECT_NEAR(total(b), 2.0, 1e-6);
  // Diagonal through texel corners: centre of (0,3) to centre of (2,1) crosses (0,3), (1,2), (2,1)
  // with lengths 1/4, 1/2, 1/4 of the stroke (the corner-touching texels get nothing).
  c = make({{0.125f, 0.125f}, {0.625f, 0.625f}});
  c.previous = {-1, 0};
  r = histogram(c, params(4, 4, Splat::Segment));
  EXPECT_FLOAT_EQ(r.image[0].buffer.at(0, 3), 1.25f);
  EXPECT_FLOAT_EQ(r.image[0].buffer.at(1, 2), 0.5f);
  EXPECT_FLOAT_EQ(r.image[0].buffer.at(2, 1), 0.25f);
  EXPECT_EQ(r.image[0].buffer.at(1, 3), 0.f);
  EXPECT_EQ(r.image[0].buffer.at(0, 2), 0.f);
  // A predecessor in another tile falls back to nearest.
  c = make({{1.5f, 0.5f}, {0.875f, 0.875f}});
  c.previous = {-1, 0};
  r = histogram(c, params(4, 4, Splat::Segment));
  EXPECT_EQ(r.image[0].buffer.at(3, 0), 1.f);
  EXPECT_EQ(total(r.image[0].buffer), 1.0);
}

TEST(Histogram, DirectionMapIsAxial) {
  // Angles 0 and 180 degrees give (cos 0, sin 0) = (1, 0); 90 degrees gives (cos 180, sin 180) = (-1, 0);
  // 45 degrees gives (cos 90, sin 90) = (0, 1). Weighted by depth.
  Contacts c = make({{0.25f, 0.75f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.25f, 0.25f}, {0.75f, 0.25f}});
  const float h = std::sqrt(0.5f);
  c.direction = {{1, 0}, {-1, 0}, {0, 1}, {h, h}, {0, 0}};
  c.depth = {1.f, 2.f, 0.5f, 1.f, 1.f};
  auto p = params(2, 2);
  p.weight = HistWeight::Depth;
  const auto r = histogram(c, p);
  ASSERT_EQ(r.direction.size(), 1u);
  const ImageBuffer& d = r.direction[0].buffer;
  ASSERT_EQ(d.channels, 2);
  EXPECT_FLOAT_EQ(d.at(0, 0, 0), 3.f);
  EXPECT_FLOAT_EQ(d.at(0, 0, 1), 0.f);
  EXPECT_FLOAT_EQ(d.at(1, 0, 0), -0.5f);
  EXPECT_NEAR(d.at(1, 0, 1), 0.f, 1e-7);
  EXPECT_NEAR(d.at(0, 1, 0), 0.f, 1e-6);
  EXPECT_NEAR(d.at(0, 1, 1), 1.f, 1e-6);
  EXPECT_EQ(d.at(1, 1, 0), 0.f);
  EXPECT_EQ(r.image[0].buffer.at(1, 1), 1.f);  // a contact without direction still counts in the image
}

// The specified sums: each contribution rounded to the nearest multiple of 2^-48, summed exactly,
// rounded to float once (written here from that statement, not with the histogram's code).
__extension__ typedef __int128 ExactSum;
ExactSum exact(double w) { return ExactSum(std::llrint(w * 0x1p48)); }
HugePageVector<float> floats_of(const std::vector<ExactSum>& s) {
  HugePageVector<float> out(s.size());
  for (size_t k = 0; k < s.size(); ++k) out[k] = float(double(s[k]) * 0x1p-48);
  return out;
}

TEST(Histogram, MatchesSerialReferenceForAnyThreadCount) {
  // Random strokes with depth weights: every splat mode gives the same bytes on 1 and 2 threads, and
  // nearest equals a serial loop written with the ceil form of the row formula.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  Contacts c;
  const size_t n = 200000;
  c.resize(n);
  for (size_t i = 0; i < n; ++i) {
    c.uv[i] = {u(rng) * 1.2f, u(rng)};
    c.depth[i] = u(rng);
    c.direction[i] = {std::cos(6.28f * u(rng)), 0.f};
    c.direction[i].y = std::sqrt(std::max(0.f, 1.f - c.direction[i].x * c.direction[i].x));
    c.previous[i] = (i % 17 == 0) ? -1 : int32_t(i - 1);
  }
  const int W = 300, H = 200;
  std::vector<ExactSum> ref(size_t(W) * size_t(H), 0);
  for (size_t i = 0; i < n; ++i) {
    if (c.uv[i].x >= 1.f) continue;
    const int x = int(std::floor(double(c.uv[i].x) * W));
    const int y = int(std::ceil((1.0 - double(c.uv[i].y)) * H)) - 1;
    ref[size_t(y) * size_t(W) + size_t(x)] += exact(c.depth[i]);
  }
  for (Splat s : {Splat::Nearest, Splat::Bilinear, Splat::Segment}) {
    auto p = params(W, H, s);
    p.weight = HistWeight::Depth;
    const auto a = histogram(c, p, 1), b = histogram(c, p, 2);
    ASSERT_EQ(a.image.size(), 2u);
    for (size_t t = 0; t < a.image.size(); ++t) {
      EXPECT_EQ(a.image[t].buffer.pixels, b.image[t].buffer.pixels);
      EXPECT_EQ(a.direction[t].buffer.pixels, b.direction[t].buffer.pixels);
    }
    if (s == Splat::Nearest) {
      EXPECT_EQ(a.image[0].buffer.pixels, floats_of(ref));
    }
    double sum_w = 0, sum_img = 0;
    for (size_t i = 0; i < n; ++i) sum_w += c.depth[i];
    for (const auto& t : a.image) sum_img += total(t.buffer);
    EXPECT_NEAR(sum_img, sum_w, 1e-6 * sum_w) << int(s);
  }
}

TEST(Histogram, SingleTileNearestPathMatchesSerialReference) {
  // One tile and nearest splatting take the path without sorting: same bytes for 1, 2 and 3 threads,
  // equal to a serial loop of the specified exact sums, for the image and the direction map.
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  Contacts c;
  const size_t n = 300000;
  c.resize(n);
  for (size_t i = 0; i < n; ++i) {
    // Clustered like a stroke so texels get many contributions.
    c.uv[i] = {0.3f + 0.2f * u(rng) * u(rng), 0.6f + 0.1f * u(rng)};
    c.depth[i] = u(rng);
    const float a = 6.2831853f * u(rng);
    c.direction[i] = {std::cos(a), std::sin(a)};
  }
  const int W = 257, H = 129;
  std::vector<ExactSum> ref(size_t(W) * size_t(H), 0), rdir(2 * size_t(W) * size_t(H), 0);
  for (size_t i = 0; i < n; ++i) {
    const int x = int(std::floor(double(c.uv[i].x) * W));
    const int y = int(std::ceil((1.0 - double(c.uv[i].y)) * H)) - 1;
    const double dx = c.direction[i].x, dy = c.direction[i].y, l2 = dx * dx + dy * dy;
    const size_t k = size_t(y) * size_t(W) + size_t(x);
    ref[k] += exact(c.depth[i]);
    rdir[2 * k] += exact(double(c.depth[i]) * ((dx * dx - dy * dy) / l2));
    rdir[2 * k + 1] += exact(double(c.depth[i]) * (2 * dx * dy / l2));
  }
  auto p = params(W, H);
  p.weight = HistWeight::Depth;
  for (int threads : {1, 2, 3}) {
    const auto r = histogram(c, p, threads);
    ASSERT_EQ(r.image.size(), 1u);
    EXPECT_EQ(r.image[0].buffer.pixels, floats_of(ref)) << threads;
    EXPECT_EQ(r.direction[0].buffer.pixels, floats_of(rdir)) << threads;
  }
}
