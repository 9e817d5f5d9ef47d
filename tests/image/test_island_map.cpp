#include <gtest/gtest.h>

#include <random>

#include "image/island_map.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {
UvLayout quad(float u0, float v0, float u1, float v1, uint32_t island) {
  UvLayout l;
  l.uv = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  l.triangles = {{0, 1, 2}, {0, 2, 3}};
  l.island = {island, island};
  return l;
}
void append(UvLayout& a, const UvLayout& b) {
  const uint32_t off = uint32_t(a.uv.size());
  a.uv.insert(a.uv.end(), b.uv.begin(), b.uv.end());
  for (auto t : b.triangles) a.triangles.push_back(t + glm::uvec3(off));
  a.island.insert(a.island.end(), b.island.begin(), b.island.end());
}
}  // namespace

TEST(IslandMap, TexelAlignedQuadCoversExactlyItsTexels) {
  // u in [0.25, 0.75), v in [0.5, 1) on 8x4: columns 2..5, rows 0..1; touching neighbours are not claimed.
  const IslandMap m = rasterize_islands(quad(0.25f, 0.5f, 0.75f, 1.f, 3), 8, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(m.at(x, y), (x >= 2 && x <= 5 && y <= 1) ? 3 : -1) << x << "," << y;
}

TEST(IslandMap, ConservativeForThinSlivers) {
  // A sliver along v = 0.3 from u = 0.05 to 0.95, far thinner than a texel, still claims the texels it
  // crosses (row 2 of 4: v in [0.25, 0.5)).
  UvLayout l;
  l.uv = {{0.05f, 0.3f}, {0.95f, 0.3f}, {0.5f, 0.3001f}};
  l.triangles = {{0, 1, 2}};
  l.island = {0};
  const IslandMap m = rasterize_islands(l, 4, 4);
  for (int x = 0; x < 4; ++x) EXPECT_EQ(m.at(x, 2), 0) << x;
  for (int x = 0; x < 4; ++x) EXPECT_EQ(m.at(x, 1), -1) << x;
}

TEST(IslandMap, SharedTexelGoesToTheIslandCoveringItsCentre) {
  // On 4 texels across, island 2 covers u < 0.55 and island 5 covers u >= 0.55. Column 2 (u in [0.5, 0.75))
  // overlaps both; its centre 0.625 is in island 5, which therefore wins over the smaller id 2.
  UvLayout l = quad(0.f, 0.f, 0.55f, 1.f, 2);
  append(l, quad(0.55f, 0.f, 1.f, 1.f, 5));
  const IslandMap m = rasterize_islands(l, 4, 1);
  EXPECT_EQ(m.at(0, 0), 2);
  EXPECT_EQ(m.at(1, 0), 2);
  EXPECT_EQ(m.at(2, 0), 5);  // overlapped by both; only island 5 covers its centre
  EXPECT_EQ(m.at(3, 0), 5);
  // Same answer whatever the triangle order.
  UvLayout r = quad(0.55f, 0.f, 1.f, 1.f, 5);
  append(r, quad(0.f, 0.f, 0.55f, 1.f, 2));
  EXPECT_EQ(rasterize_islands(r, 4, 1, 1001, 2).id, m.id);
}

TEST(IslandMap, UdimTileOffsetAndBoxes) {
  UvLayout l = quad(1.25f, 0.f, 1.5f, 0.5f, 0);  // tile 1002, local u [0.25, 0.5), v [0, 0.5)
  append(l, quad(0.f, 0.f, 0.5f, 1.f, 1));       // tile 1001
  const IslandMap t2 = rasterize_islands(l, 4, 4, 1002);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(t2.at(x, y), (x == 1 && y >= 2) ? 0 : -1);
  const auto boxes = island_boxes(rasterize_islands(l, 4, 4, 1001));
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].island, 1);
  EXPECT_EQ(boxes[0].x0, 0);
  EXPECT_EQ(boxes[0].x1, 2);
  EXPECT_EQ(boxes[0].y0, 0);
  EXPECT_EQ(boxes[0].y1, 4);
  UvLayout bad = l;
  bad.triangles.push_back({0, 1, 99});
  bad.island.push_back(0);
  EXPECT_THROW(rasterize_islands(bad, 4, 4), std::invalid_argument);
}

namespace {
// Area of triangle (x, y) intersected with the square [x0, x0+1] x [y0, y0+1], by clipping against the
// square's four sides.
double overlap_area(const double* tx, const double* ty, double x0, double y0) {
  std::vector<std::pair<double, double>> poly = {{tx[0], ty[0]}, {tx[1], ty[1]}, {tx[2], ty[2]}};
  auto clip = [&](auto inside, auto cross) {
    std::vector<std::pair<double, double>> out;
    for (size_t k = 0; k < poly.size(); ++k) {
      const auto a = poly[k], b = poly[(k + 1) % poly.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) out.push_back(cross(a, b));
    }
    poly = out;
  };
  auto at_x = [](double X) {
    return [X](std::pair<double, double> a, std::pair<double, double> b) {
      const double f = (X - a.first) / (b.first - a.first);
      return std::make_pair(X, a.second + f * (b.second - a.second));
    };
  };
  auto at_y = [](double Y) {
    return [Y](std::pair<double, double> a, std::pair<double, double> b) {
      const double f = (Y - a.second) / (b.second - a.second);
      return std::make_pair(a.first + f * (b.first - a.first), Y);
    };
  };
  clip([&](auto p) { return p.first >= x0; }, at_x(x0));
  clip([&](auto p) { return p.first <= x0 + 1; }, at_x(x0 + 1));
  clip([&](auto p) { return p.second >= y0; }, at_y(y0));
  clip([&](auto p) { return p.second <= y0 + 1; }, at_y(y0 + 1));
  double a = 0;
  for (size_t k = 0; k < poly.size(); ++k) {
    const auto p = poly[k], q = poly[(k + 1) % poly.size()];
    a += p.first * q.second - q.first * p.second;
  }
  return std::abs(a) / 2;
}
}  // namespace

TEST(IslandMap, EqualsPerTexelOverlapAreaReference) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-0.1f, 1.1f);
  const int W = 23, H = 17;
  for (int trial = 0; trial < 40; ++trial) {
    UvLayout l;
    l.uv = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    if (trial % 4 == 0) l.uv[2] = l.uv[0] + 0.02f * (l.uv[1] - l.uv[0]) + glm::vec2(0.001f, 0.f);  // slivers
    l.triangles = {{0, 1, 2}};
    l.island = {7};
    const IslandMap m = rasterize_islands(l, W, H);
    double tx[3], ty[3];
    for (int k = 0; k < 3; ++k) {
      tx[k] = double(l.uv[size_t(k)].x) * W;
      ty[k] = (1.0 - double(l.uv[size_t(k)].y)) * H;
    }
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        ASSERT_EQ(m.at(x, y) == 7, overlap_area(tx, ty, x, y) > 1e-9) << trial << " " << x << "," << y;
  }
}
