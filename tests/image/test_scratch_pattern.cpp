#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "image/builtin_textures.h"
#include "image/material_presets.h"
#include "image/scratch_pattern.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {
ScratchParams small(int n) {
  ScratchParams p;
  p.width = p.height = n;
  return p;
}
// Mean absolute difference between horizontal (dx=1) and vertical (dy=1) neighbours of channel c.
std::pair<double, double> neighbour_diffs(const ImageBuffer& b, int c) {
  double h = 0, v = 0;
  for (int y = 0; y + 1 < b.height; ++y)
    for (int x = 0; x + 1 < b.width; ++x) {
      h += std::abs(b.at(x + 1, y, c) - b.at(x, y, c));
      v += std::abs(b.at(x, y + 1, c) - b.at(x, y, c));
    }
  return {h, v};
}
}  // namespace

TEST(ScratchPattern, DeterministicBoundedAndSeeded) {
  const ScratchImages a = scratch_pattern(small(160), nullptr, 1),
                      b = scratch_pattern(small(160), nullptr, 2);
  EXPECT_EQ(a.color.pixels, b.color.pixels);
  EXPECT_EQ(a.height.pixels, b.height.pixels);
  ASSERT_EQ(a.color.channels, 4);
  double covered = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) {
      const float al = a.color.at(x, y, 3), h = a.height.at(x, y);
      ASSERT_TRUE(al >= 0.f && al <= 1.f);
      ASSERT_TRUE(h >= 0.f && h <= 1.f);
      if (al > 0.f) {
        covered += 1;
        EXPECT_LT(h, 1.f);  // where there is a stroke there is a groove
      }
    }
  const double frac = covered / (160.0 * 160.0);
  EXPECT_GT(frac, 0.05);
  EXPECT_LT(frac, 0.9);
  ScratchParams other = small(160);
  other.seed = 2;
  EXPECT_NE(scratch_pattern(other).color.pixels, a.color.pixels);
  other = small(160);
  other.density = 0;
  for (float v : scratch_pattern(other).height.pixels) ASSERT_EQ(v, 1.f);
}

TEST(ScratchPattern, StrokesFollowTheDirectionMap) {
  // A direction map saying "horizontal everywhere" (cos 2t = 1, sin 2t = 0): strokes run along rows, so the
  // coverage changes much less between horizontal neighbours than between vertical ones. Vertical (t = 90
  // degrees: cos 2t = -1) gives the opposite.
  ScratchParams p = small(200);
  p.curvature = 0;
  ImageBuffer horiz(50, 50, 2, 0.f), vert(50, 50, 2, 0.f);
  for (size_t i = 0; i < horiz.pixels.size(); i += 2) {
    horiz.pixels[i] = 1.f;
    vert.pixels[i] = -1.f;
  }
  const auto [hh, hv] = neighbour_diffs(scratch_pattern(p, &horiz).color, 3);
  EXPECT_LT(hh * 2.0, hv);
  const auto [vh, vv] = neighbour_diffs(scratch_pattern(p, &vert).color, 3);
  EXPECT_LT(vv * 2.0, vh);
}

TEST(BuiltinTextures, BluePaintedMetalAndErrors) {
  const Image blue = builtin_texture("blue", 8, 4);
  EXPECT_EQ(blue.role, ImageRole::Color);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(blue.first().at(x, y, 0), 0.f);
      EXPECT_EQ(blue.first().at(x, y, 2), 1.f);
    }
  const ImageBuffer pm = painted_metal(256, 256, 7, 2);
  EXPECT_EQ(pm.pixels, painted_metal(256, 256, 7, 1).pixels);
  double mean[3] = {0, 0, 0}, var = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x)
      for (int c = 0; c < 3; ++c) mean[c] += pm.at(x, y, c) / 65536.0;
  EXPECT_GT(mean[2], mean[0]);  // blue-grey paint
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) var += std::pow(pm.at(x, y, 2) - mean[2], 2) / 65536.0;
  EXPECT_GT(std::sqrt(var), 0.003);  // not flat
  // Tileable: the seam between the last and first column is no bigger than an ordinary neighbour step.
  double seam = 0, step = 0;
  for (int y = 0; y < 256; ++y) {
    seam += std::abs(pm.at(255, y, 2) - pm.at(0, y, 2));
    step += std::abs(pm.at(128, y, 2) - pm.at(127, y, 2));
  }
  EXPECT_LT(seam, 3 * step + 1e-3);
  EXPECT_THROW(builtin_texture("nope", 4, 4), std::invalid_argument);
  EXPECT_EQ(builtin_texture("procedural", 64, 32).first().channels, 4);
}

namespace {
constexpr double kPi = 3.14159265358979323846;

// Direction map (cos 2t, sin 2t) of an image-space direction field f(x, y) -> (dx, dy), y down; t is the
// UV-space angle (V up), as the histogram writes it.
template <class F>
ImageBuffer direction_map(int n, F f) {
  ImageBuffer d(n, n, 2, 0.f);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const auto [dx, dy] = f(x + 0.5, y + 0.5);
      const double t = std::atan2(-dy, dx);
      d.at(x, y, 0) = float(std::cos(2 * t));
      d.at(x, y, 1) = float(std::sin(2 * t));
    }
  return d;
}

// Angle in degrees between two undirected lines.
double axial_angle(double ax, double ay, double bx, double by) {
  const double c = std::abs(ax * bx + ay * by) / (std::hypot(ax, ay) * std::hypot(bx, by));
  return std::acos(std::min(1.0, c)) * 180 / kPi;
}
}  // namespace

TEST(ScratchPattern, StrokesAlongCircularMotionStayOnTheTrack) {
  // Motion in circles around the centre, contacts only in an annulus: every segment of every stroke must
  // run along the circle's tangent there (analytic), and no point may leave the annulus.
  const int n = 256;
  const double c = n / 2.0;
  const ImageBuffer dir = direction_map(n, [&](double x, double y) { return std::pair(-(y - c), x - c); });
  ImageBuffer wear(n, n, 1, 0.f);
  auto radius = [&](double x, double y) { return std::hypot(x - c, y - c); };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double r = radius(x + 0.5, y + 0.5);
      wear.at(x, y) = (r > 30 && r < 110) ? 1.f : 0.f;
    }
  ScratchParams p = small(n);
  p.density = 1500;
  const auto paths = scratch_stroke_paths(p, &dir, {&wear, false});
  ASSERT_GT(paths.size(), 300u);  // about 1500 * the annulus' share of the tile (0.58)
  std::vector<double> angles;
  for (const StrokePath& s : paths)
    for (size_t k = 0; k + 1 < s.points.size(); ++k) {
      const auto a = s.points[k], b = s.points[k + 1];
      const double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]);
      angles.push_back(axial_angle(b[0] - a[0], b[1] - a[1], -(my - c), mx - c));
      const int tx = int(std::floor(a[0])), ty = int(std::floor(a[1]));
      ASSERT_TRUE(tx >= 0 && tx < n && ty >= 0 && ty < n && wear.at(tx, ty) > 0) << a[0] << " " << a[1];
    }
  std::sort(angles.begin(), angles.end());
  std::printf("%zu strokes, %zu segments: median angle to the motion %.2f deg, 90th percentile %.2f deg\n",
              paths.size(), angles.size(), angles[angles.size() / 2], angles[angles.size() * 9 / 10]);
  EXPECT_LT(angles[angles.size() / 2], 10.0);
  EXPECT_LT(angles[angles.size() * 9 / 10], 20.0);
}

TEST(ScratchPattern, StrokesEndWhereTheMotionTurnsInsteadOfHooking) {
  // Horizontal motion on the left, vertical on the right (a drawer's travel turning a corner): a stroke
  // may not turn by more than max_turn (45 degrees) from its start. With max_turn = 180 the same strokes
  // do hook, so the check can fail.
  const int n = 256;
  const ImageBuffer dir = direction_map(
      n, [&](double x, double) { return x < n / 2.0 ? std::pair(1.0, 0.0) : std::pair(0.0, 1.0); });
  auto largest_turn = [&](const ScratchParams& p) {
    double worst = 0;
    for (const StrokePath& s : scratch_stroke_paths(p, &dir)) {
      const auto a = s.points[0], b = s.points[1];
      for (size_t k = 1; k + 1 < s.points.size(); ++k) {
        const auto u = s.points[k], v = s.points[k + 1];
        worst = std::max(worst, axial_angle(b[0] - a[0], b[1] - a[1], v[0] - u[0], v[1] - u[1]));
      }
    }
    return worst;
  };
  ScratchParams p = small(n);
  p.density = 800;
  p.length = 0.2;
  const double ends = largest_turn(p);
  std::printf("largest turn of a stroke from its start: %.1f deg (max_turn 45)\n", ends);
  EXPECT_LT(ends, 50.0);  // 45 plus one step's curvature and the map's smoothing
  p.max_turn = kPi;
  EXPECT_GT(largest_turn(p), 70.0);
}

TEST(ScratchPattern, StrokesAreAsDenseAsTheWear) {
  // Wear 0.2 on the left half, 0.8 on the right, none in the top quarter: strokes start 4x as often on the
  // right (expected 0.75 * 4000 * 0.2 / 2 = 300 and 1200), never in the top quarter.
  const int n = 200;
  ImageBuffer wear(n, n, 1, 0.f);
  for (int y = n / 4; y < n; ++y)
    for (int x = 0; x < n; ++x) wear.at(x, y) = x < n / 2 ? 0.2f : 0.8f;
  ScratchParams p = small(n);
  p.density = 4000;
  int left = 0, right = 0;
  for (const StrokePath& s : scratch_stroke_paths(p, nullptr, {&wear, false})) {
    ASSERT_GE(s.points[0][1], n / 4.0);
    (s.points[0][0] < n / 2.0 ? left : right) += 1;
  }
  // Binomial sd: sqrt(4000 * 0.075 * 0.925) = 17 and sqrt(4000 * 0.3 * 0.7) = 29; strokes shorter than 2
  // points (a start right at a wear edge) are dropped, a few percent at most.
  EXPECT_NEAR(left, 300, 60);
  EXPECT_NEAR(right, 1200, 120);
}

TEST(MaterialPresets, HardnessSetsHowReadilyASurfaceScratches) {
  EXPECT_DOUBLE_EQ(scratch_severity(6, 3), 1.0);
  EXPECT_DOUBLE_EQ(scratch_severity(6, 2), 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(scratch_severity(6, 9), 0.05);  // anodic oxide is harder than steel: hardly a mark
  EXPECT_DOUBLE_EQ(scratch_severity(10, 0), 1.5);
  for (const std::string& n : material_preset_names()) ASSERT_NE(find_material_preset(n), nullptr) << n;
  EXPECT_EQ(find_material_preset("unobtainium"), nullptr);
  // Severity 0.05 keeps 5% of the strokes (binomial sd sqrt(2000 * 0.05 * 0.95) = 10).
  ScratchParams p = small(128);
  p.density = 2000;
  const size_t all = scratch_stroke_paths(p).size();
  EXPECT_EQ(all, 2000u);
  p.severity = scratch_severity(6, 9);
  EXPECT_NEAR(double(scratch_stroke_paths(p).size()), 100.0, 35.0);
}
