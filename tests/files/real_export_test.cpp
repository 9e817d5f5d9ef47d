// "With --set scene=robot.glb --set scratcher=arm --set scratchee=body --set base=body_albedo.png it works
// on a real export" (issue 6): the shipped default graph, run by the graphrun binary from a folder that
// does not hold it, on a binary glTF written the way a DCC exports one (Maya namespace on the arm, a
// transform parent, per-face UVs on the arm's box) and a PNG base texture of the body.
//
// The scene (Y up, scene units; the graph's defaults apply: threshold 1.5, frames = the animation's own
// range 0..256 (keys at 0 s and 256/24 s, which sit on 24 fps frames), surface points spaced at a
// sixteenth of the threshold ((16 / 1.5)^2 = 113.78 per square unit), 1024 x 1024 maps):
//   "body":    the square y = 0, x and z in [-10, 10], front face +Y, glTF UV (u, v_gltf) =
//              ((x + 10) / 20, (z + 10) / 20) (V runs down the image).
//   "rig":     a transform, translation (0, 1.5, -5), parent of
//   "rig:arm": the box [-1, 1]^3, translation LINEAR from (-5, 0, 0) at t = 0 to (5, 0, 0) at t = 256/24 s,
//              i.e. centre x(f) = -5 + 10 f / 256 at frame f.
// Hand-derived footprint: the box's bottom face is 0.5 above the body, its top 2.5 (out of reach), its
// side faces are in reach up to 1.5; everything in reach projects straight down. Over frames 1..256 the
// in-reach points cover x in [x(0) - 1, x(256) + 1] = [-6, 6], z in [-6, -4], i.e. u in [0.2, 0.8],
// v_gltf in [0.2, 0.3]; texels (glTF V-down: (floor(u W), floor(v_gltf H))):
// columns floor(204.8) .. floor(819.2) = 204 .. 819, rows floor(204.8) .. floor(307.2) = 204 .. 307.
// The side faces lie exactly on those bounds, so with points on every face the box is met exactly.
// Contacts: in-reach area = bottom 4 + four side faces x 2 (their lower halves) = 12 square units, x
// 113.78 points per square unit x 257 frames = 350891.
#include <gtest/gtest.h>

#include <cmath>

#include "graphrun_support.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {
namespace {

// Box [-1, 1]^3 with 4 vertices per face (per-face UVs, as exporters split them), wound outwards:
// corner = n + s a + t b with a x b = n, triangles (0,1,2), (0,2,3): (c1 - c0) x (c2 - c0) = 4 n.
void box_mesh(std::vector<Vec3>& pos, std::vector<Vec2>& uv, std::vector<uint16_t>& tris) {
  const Vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1}, nX{-1, 0, 0}, nY{0, -1, 0}, nZ{0, 0, -1};
  const Vec3 faces[6][3] = {{X, Y, Z}, {nX, Z, Y}, {Y, Z, X}, {nY, X, Z}, {Z, X, Y}, {nZ, Y, X}};
  const float st[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (auto& f : faces) {
    const uint16_t base = uint16_t(pos.size());
    for (auto& c : st) {
      Vec3 p;
      for (int k = 0; k < 3; ++k)
        p[size_t(k)] = f[0][size_t(k)] + c[0] * f[1][size_t(k)] + c[1] * f[2][size_t(k)];
      pos.push_back(p);
      uv.push_back({0.5f + 0.5f * c[0], 0.5f - 0.5f * c[1]});
    }
    tris.insert(tris.end(),
                {base, uint16_t(base + 1), uint16_t(base + 2), base, uint16_t(base + 2), uint16_t(base + 3)});
  }
}

fs::path write_robot_glb(const TempDir& dir) {
  GltfBuilder b;
  // Body corners wound so the front is +Y: (0,0,20) x (20,0,20) = (0,400,0).
  const std::vector<Vec3> body = {{-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10}};
  std::vector<Vec2> body_uv;
  for (auto& p : body) body_uv.push_back({(p[0] + 10) / 20, (p[2] + 10) / 20});
  const int body_mesh = b.add_mesh("bodyShape", body, body_uv, {0, 1, 2, 0, 2, 3});
  std::vector<Vec3> pos;
  std::vector<Vec2> uv;
  std::vector<uint16_t> tris;
  box_mesh(pos, uv, tris);
  const int arm_mesh = b.add_mesh("rig:armShape", pos, uv, tris);
  b.add_node({{"name", "body"}, {"mesh", body_mesh}}, true);
  const int arm = b.add_node({{"name", "rig:arm"}, {"mesh", arm_mesh}}, false);
  b.add_node({{"name", "rig"}, {"translation", {0.0, 1.5, -5.0}}, {"children", {arm}}}, true);
  b.animate_translation(arm, {0.f, float(256.0 / 24.0)}, {{-5, 0, 0}, {5, 0, 0}});
  const fs::path file = dir / "robot.glb";
  write_file(file, b.glb_bytes());
  return file;
}

// body_albedo.png, 40 x 24 (neither the maps' size nor their aspect): rows 0..11 (the top) one colour,
// rows 12..23 another, so a flipped or resampled base shows.
constexpr int kBaseW = 40, kBaseH = 24;
const uint8_t kTop[3] = {200, 60, 40}, kBottom[3] = {40, 60, 200};
fs::path write_base_png(const TempDir& dir) {
  std::vector<uint8_t> rgb;
  for (int y = 0; y < kBaseH; ++y)
    for (int x = 0; x < kBaseW; ++x)
      for (int c = 0; c < 3; ++c) rgb.push_back(y < kBaseH / 2 ? kTop[c] : kBottom[c]);
  const fs::path file = dir / "body_albedo.png";
  EXPECT_TRUE(write_png(file, kBaseW, kBaseH, rgb));
  return file;
}

TEST(RealExport, GlbWithNamespacedArmAndPngBaseRunsThroughGraphrun) {
  TempDir dir("glb");
  const fs::path glb = write_robot_glb(dir), png = write_base_png(dir);
  const fs::path out = dir / "out";
  // Installed-style: a bare graph name, run from a folder that does not contain it.
  const CommandResult r = run_graphrun(
      dir.path(), "scratch_default.json --no-cache -q --set scene=" + glb.string() +
                      " --set scratcher=arm --set scratchee=body --set resolution=[1024,1024] --set base=" +
                      png.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& f : default_graph_outputs())
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f << "\n" << r.output;

  const Picture counts = read_picture(out / "counts.exr");
  ASSERT_EQ(counts.width, 1024);
  ASSERT_EQ(counts.height, 1024);
  ASSERT_EQ(counts.channels, 1);
  const LitBox lit = lit_box(counts);
  ASSERT_GT(lit.count, 0u) << "no contacts: the arm brushes the body on every frame";
  // Where the arm passes (header comment): exactly columns 204..819, rows 204..307.
  EXPECT_EQ(lit.x0, 204);
  EXPECT_EQ(lit.x1, 819);
  EXPECT_EQ(lit.y0, 204);
  EXPECT_EQ(lit.y1, 307);
  // 350891 contacts from the in-reach area; the stratified point count per face varies a little.
  EXPECT_NEAR(lit.total, 350891.0, 0.05 * 350891.0);

  // The data maps and the heat map follow `resolution`.
  for (const char* f : {"density.exr", "heatmap.png"}) {
    const Picture p = read_picture(out / f);
    EXPECT_EQ(p.width, 1024) << f;
    EXPECT_EQ(p.height, 1024) << f;
  }
  // The heat map is transparent where no contact (docs/graphrun.md, the default outputs). Every texel with a
  // contact is opaque (colormap.h: alpha 1 for any positive value); a texel that no contact reaches, even
  // through the 3-texel box filter, is transparent (whether the heat map is masked by the raw counts or not).
  const Picture heat = read_picture(out / "heatmap.png");
  ASSERT_EQ(heat.channels, 4);
  size_t bad_opaque = 0, bad_clear = 0;
  for (int y = 0; y < heat.height; ++y)
    for (int x = 0; x < heat.width; ++x) {
      const float a = heat.at(x, y, 3);
      if (counts.at(x, y) > 0) {
        bad_clear += a != 1.f;
        continue;
      }
      bool reached = false;
      for (int dy = -3; dy <= 3 && !reached; ++dy)
        for (int dx = -3; dx <= 3 && !reached; ++dx) {
          const int xx = x + dx, yy = y + dy;
          reached = xx >= 0 && yy >= 0 && xx < counts.width && yy < counts.height && counts.at(xx, yy) > 0;
        }
      if (!reached) bad_opaque += a != 0.f;
    }
  EXPECT_EQ(bad_clear, 0u) << "texels with contacts that the heat map does not show";
  EXPECT_EQ(bad_opaque, 0u) << "heat map texels far from any contact that are not transparent";

  // composite.over documents: "The result has bg's size ... fg and mask of another size are resampled".
  // bg is the base texture, which image.read keeps at its own size: albedo and overlay are the base's
  // 40 x 24, and height and normal (made from albedo) follow it.
  for (const char* f : {"albedo.png", "overlay.png", "height.png", "normal.png"}) {
    const Picture p = read_picture(out / f);
    EXPECT_EQ(p.width, kBaseW) << f;
    EXPECT_EQ(p.height, kBaseH) << f;
  }
  const Picture albedo = read_picture(out / "albedo.png");
  ASSERT_EQ(albedo.width, kBaseW);
  ASSERT_EQ(albedo.height, kBaseH);
  ASSERT_GE(albedo.channels, 3);
  // On the base's 40 x 24 grid the footprint is columns floor(0.2020 * 40) .. floor(0.8 * 40 - eps) = 8 ..
  // 31, rows floor(0.2 * 24) .. floor(0.3 * 24) = 4 .. 7. Two texels beyond it (the resampling filter's reach
  // when shrinking the mask, plus the 3-texel box filter of 1024) the base must come through unchanged, in
  // its own orientation.
  int changed_inside = 0;
  for (int y = 0; y < kBaseH; ++y)
    for (int x = 0; x < kBaseW; ++x) {
      const uint8_t* want = y < kBaseH / 2 ? kTop : kBottom;
      const bool near_footprint = x >= 6 && x <= 33 && y >= 2 && y <= 9;
      bool same = true;
      for (int c = 0; c < 3; ++c)
        same = same && std::fabs(albedo.at(x, y, c) * 255.f - float(want[c])) <= 1.f;
      if (!near_footprint) {
        EXPECT_TRUE(same) << "albedo texel " << x << "," << y << " should be the base's";
      }
      if (x >= 8 && x <= 31 && y >= 4 && y <= 7 && !same) ++changed_inside;
    }
  // The footprint's 24 x 4 texels: the scratch alpha is at least the 0.2 padding wherever the heat map is
  // not empty, so nearly all of them must differ from the base.
  EXPECT_GE(changed_inside, 72) << "scratches missing where the arm passed";
}

}  // namespace
}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
