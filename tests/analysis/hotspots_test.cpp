#include "analysis/hotspots.h"

#include <gtest/gtest.h>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

// Two blobs of known mass on an empty 100x100 map: shares and peaks are worked out by hand.
TEST(Hotspots, FindsPeaksSharesAndPositions) {
  ImageBuffer map(100, 100, 1, 0.f);
  map.at(20, 30) = 6.f;  // peak of blob A, total mass 6 + 2 = 8
  map.at(21, 30) = 2.f;
  map.at(70, 80) = 3.f;  // blob B, mass 3 + 1 = 4
  map.at(70, 81) = 1.f;
  Contacts c;
  c.resize(3);
  // Texel (20, 30) covers u in [0.20, 0.21), v in [1 - 31/100, 1 - 30/100) = [0.69, 0.70).
  c.uv[0] = {0.205f, 0.695f}, c.position[0] = {1, 0, 0};
  c.uv[1] = {0.205f, 0.695f}, c.position[1] = {3, 0, 0};
  c.uv[2] = {0.705f, 0.195f}, c.position[2] = {0, 5, 0};  // texel (70, 80)
  HotspotOptions opt;
  opt.count = 3;
  opt.radius = 0.05;  // 5 texels
  auto spots = find_hotspots(map, c, {}, opt);
  ASSERT_EQ(spots.size(), 2u);  // nothing left after two regions
  EXPECT_EQ(spots[0].x, 20);
  EXPECT_EQ(spots[0].y, 30);
  EXPECT_FLOAT_EQ(spots[0].peak, 6.f);
  EXPECT_NEAR(spots[0].share, 8.0 / 12.0, 1e-12);
  EXPECT_NEAR(spots[0].uv.x, 0.205f, 1e-6);
  EXPECT_NEAR(spots[0].uv.y, 0.695f, 1e-6);
  EXPECT_EQ(spots[0].contacts, 2u);
  EXPECT_FLOAT_EQ(spots[0].position.x, 2.f);  // mean of x = 1 and x = 3
  EXPECT_NEAR(spots[1].share, 4.0 / 12.0, 1e-12);
  EXPECT_FLOAT_EQ(spots[1].position.y, 5.f);
}

TEST(Hotspots, EmptyMapHasNone) {
  ImageBuffer map(8, 8, 1, 0.f);
  EXPECT_TRUE(find_hotspots(map, Contacts{}, {}, {}).empty());
}

}  // namespace
TEXGRAPH_END_NAMESPACE  // namespace texgraph
