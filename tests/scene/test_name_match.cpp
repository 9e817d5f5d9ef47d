#include <gtest/gtest.h>

#include "scene/name_match.h"

using namespace texgraph::scene;

TEST(NameMatch, Globs) {
  EXPECT_TRUE(glob_match("arm", "arm"));
  EXPECT_FALSE(glob_match("arm", "arm1"));
  EXPECT_TRUE(glob_match("arm*", "arm"));
  EXPECT_TRUE(glob_match("arm*", "arm_left"));
  EXPECT_TRUE(glob_match("*_left", "arm_left"));
  EXPECT_TRUE(glob_match("a*m*t", "arm_left"));
  EXPECT_FALSE(glob_match("a*m*x", "arm_left"));
  EXPECT_TRUE(glob_match("?late", "plate"));
  EXPECT_FALSE(glob_match("?late", "late"));
  EXPECT_TRUE(glob_match("wheel[12]", "wheel2"));
  EXPECT_FALSE(glob_match("wheel[12]", "wheel3"));
  EXPECT_TRUE(glob_match("wheel[0-9]", "wheel7"));
  EXPECT_TRUE(glob_match("wheel[!0-9]", "wheelx"));
  EXPECT_TRUE(glob_match("nodes[[]3]", "nodes[3]"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_FALSE(glob_match("Arm", "arm")) << "case-sensitive like the DCCs";
}

TEST(NameMatch, MayaNamespacesAreIgnored) {
  EXPECT_EQ(strip_namespace("rig:arm"), "arm");
  EXPECT_EQ(strip_namespace("a:b:arm"), "arm");
  EXPECT_EQ(strip_namespace("arm"), "arm");
  EXPECT_TRUE(name_matches("arm", "rig:arm"));
  EXPECT_TRUE(name_matches("arm", "a:b:arm"));
  EXPECT_TRUE(name_matches("rig:arm", "rig:arm"));
  EXPECT_TRUE(name_matches("other:arm", "rig:arm"));  // both sides' namespaces drop
  EXPECT_TRUE(name_matches("ar*", "char1:arm"));
  EXPECT_FALSE(name_matches("rig", "rig:arm"));
}
