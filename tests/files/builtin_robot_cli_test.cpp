// The default graph on the second built-in scene from the command line: --set scene=builtin:robot
// --set scratchee=body (the scratcher keeps the default name "arm", which the robot's forearm has).
//
// Hand-derived from nodes/scene/builtin_robot.h: the turret turns about +Y by yaw(f) = -100 deg *
// cos(2 pi f / 512), so frames 1..256 sweep yaw from -99.99 to +100 degrees; the forearm hangs in the
// turret's XY plane, so it brushes the body at the angle a = yaw (measured from +X toward -Z, as the body's
// u = a / 2 pi is). Contacts are therefore at u in [0, 0.2778] (a >= 0) and [0.7222, 1) (a < 0, wrapped),
// widened by the forearm's half-width seen from the axis, atan(0.25 / 2.95) = 4.8 deg, and by at most one
// 5.6-degree facet of the 64-sided body: never in u in (0.2778 + 0.05, 0.7222 - 0.05), and on both sides.
#include <gtest/gtest.h>

#include "graphrun_support.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {
namespace {

TEST(BuiltinRobotCli, DefaultGraphOnTheRobotExitsZeroWithContactsWhereTheArmSweeps) {
  TempDir dir("robot");
  const fs::path out = dir / "out";
  const CommandResult r = run_graphrun(
      dir.path(), "scratch_default.json --no-cache -q --set scene=builtin:robot --set scratchee=body --out " +
                      out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& f : default_graph_outputs()) EXPECT_TRUE(fs::is_regular_file(out / f)) << f;

  const Picture counts = read_picture(out / "counts.exr");
  ASSERT_EQ(counts.width, 1024);
  ASSERT_EQ(counts.height, 1024);
  const LitBox lit = lit_box(counts);
  ASSERT_GT(lit.count, 0u) << "no contacts on the robot's body";
  const double lo = 100.0 / 360 + 0.05, hi = 1 - 100.0 / 360 - 0.05;
  size_t left = 0, right = 0;
  for (int y = 0; y < counts.height; ++y)
    for (int x = 0; x < counts.width; ++x) {
      if (counts.at(x, y) == 0.f) continue;
      const double u = (x + 0.5) / counts.width;
      EXPECT_FALSE(u > lo && u < hi) << "contact at texel " << x << "," << y << " (u " << u
                                     << ") where the arm never sweeps";
      (u <= lo ? left : right)++;
    }
  EXPECT_GT(left, 0u) << "no contacts at yaw >= 0";
  EXPECT_GT(right, 0u) << "no contacts at yaw < 0";
}

}  // namespace
}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
