// The automatic UV layout on closed UV-less surfaces: no overlaps (rasterised), no flipped or flat
// triangles, charts a padding apart, one texel density on every chart (within 10%), angle
// distortion measured, the same bytes for any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <iostream>

#include "scene/uv_generate.h"
#include "scene/uv_pack.h"
#include "uv_layout_checks.h"
#include "uv_test_meshes.h"

namespace {

using texgraph::scene::generate_uvs;
using texgraph::scene::GeneratedUvs;
using texgraph::scene::UvGenerateOptions;

uvtest::LayoutReport check(const char* name, const uvtest::Mesh& m, const GeneratedUvs& g) {
  const UvGenerateOptions defaults;
  const uvtest::LayoutReport r = uvtest::check_layout(m.positions, g, defaults.padding);
  std::cout << name << ": " << r.triangles << " triangles, " << r.charts << " charts, angle error mean "
            << r.mean_angle_error << " deg, max " << r.max_angle_error << " deg, density spread "
            << r.density_spread << ", UV area used " << r.used_fraction << "\n";
  // The layout's vertices copy input vertices at the same place, triangle by triangle.
  EXPECT_EQ(g.triangles.size(), m.triangles.size());
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(m.positions[g.source_vertex[g.triangles[t][k]]], m.positions[m.triangles[t][k]]) << t;
  EXPECT_TRUE(r.inside_unit_square);
  EXPECT_GT(r.min_signed_area, 0.0) << "a triangle is flipped or has no UV area";
  EXPECT_EQ(r.overlap_texels, 0u);
  EXPECT_EQ(r.padding_conflicts, 0u);
  EXPECT_LE(r.density_spread, 1.10);
  return r;
}

TEST(UvGenerate, CubeGetsOneSquareChartPerFace) {
  const uvtest::Mesh m = uvtest::cube(8);
  const GeneratedUvs g = generate_uvs(m.positions, m.triangles);
  const auto r = check("cube", m, g);
  EXPECT_EQ(g.chart_count, 6u);  // the 12 edges are 90 degrees: sharp
  // A flat face flattens without distortion.
  EXPECT_LT(r.max_angle_error, 1e-3);
  // Six equal squares on shelves of three: 3 x 2 of side (1 - 3 padding) / 3 at best.
  EXPECT_GT(r.used_fraction, 0.5);
}

TEST(UvGenerate, Cylinder) {
  const uvtest::Mesh m = uvtest::cylinder(64, 16, 8);
  const GeneratedUvs g = generate_uvs(m.positions, m.triangles);
  const auto r = check("cylinder", m, g);
  EXPECT_GE(g.chart_count, 5u);  // two caps, and a side that turns 360 degrees in steps of at most 120
  EXPECT_LT(r.mean_angle_error, 2.0);
}

TEST(UvGenerate, Sphere) {
  const uvtest::Mesh m = uvtest::sphere(64, 32);
  const GeneratedUvs g = generate_uvs(m.positions, m.triangles);
  const auto r = check("sphere", m, g);
  EXPECT_LT(r.mean_angle_error, 3.0);
}

TEST(UvGenerate, Torus) {
  const uvtest::Mesh m = uvtest::torus(96, 32);
  const GeneratedUvs g = generate_uvs(m.positions, m.triangles);
  const auto r = check("torus", m, g);
  EXPECT_LT(r.mean_angle_error, 3.0);
}

TEST(UvGenerate, MechanicalPart50k) {
  const uvtest::Mesh m = uvtest::gear(24, 40, 6, 7);
  ASSERT_GE(m.triangles.size(), 49000u);
  const GeneratedUvs g = generate_uvs(m.positions, m.triangles);
  const auto r = check("gear", m, g);
  EXPECT_LT(r.mean_angle_error, 3.0);
}

TEST(UvGenerate, ChartsAboveTheCapAreSplit) {
  // A flat 60 x 50 grid (6,000 triangles) is one chart, but with a cap of 4,000: two pieces or more,
  // each still undistorted and at the same density.
  const uvtest::Mesh m = uvtest::grid_surface(60, 50, false, false, false, [](double u, double v) {
    return glm::vec3(float(3 * u), 0.f, float(-2.5 * v));
  });
  UvGenerateOptions capped;
  capped.max_chart_triangles = 4000;
  const GeneratedUvs g = generate_uvs(m.positions, m.triangles, {}, capped);
  const auto r = check("flat grid", m, g);
  EXPECT_GE(g.chart_count, 2u);
  EXPECT_LT(r.max_angle_error, 1e-2);
  EXPECT_EQ(generate_uvs(m.positions, m.triangles).chart_count, 1u);
}

TEST(UvGenerate, SameBytesForAnyThreadCount) {
  const uvtest::Mesh m = uvtest::gear(24, 16, 4, 4);  // 12k triangles, about 100 charts
  GeneratedUvs one, many;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = generate_uvs(m.positions, m.triangles);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 4);
    many = generate_uvs(m.positions, m.triangles);
  }
  ASSERT_EQ(one.uv.size(), many.uv.size());
  EXPECT_EQ(std::memcmp(one.uv.data(), many.uv.data(), one.uv.size() * sizeof(glm::vec2)), 0);
  EXPECT_EQ(one.source_vertex, many.source_vertex);
  EXPECT_EQ(one.chart, many.chart);
}

TEST(UvGenerate, CoincidentPartsInDifferentGroupsAreChartedApart) {
  // Two squares sharing an edge, in one plane: one chart, unless they belong to different parts.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}};
  const std::vector<glm::uvec3> t = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  EXPECT_EQ(generate_uvs(p, t).chart_count, 1u);
  EXPECT_EQ(generate_uvs(p, t, {0, 0, 0, 0, 1, 1, 1, 1}).chart_count, 2u);
}

TEST(UvGenerate, RejectsBadInput) {
  EXPECT_THROW(generate_uvs({{0, 0, 0}}, {{0, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(generate_uvs({{0, 0, NAN}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}), std::invalid_argument);
}

}  // namespace

// The packer alone on many rectangles of random proportions (a fixed generator): every pair at least
// the padding apart (brute force over all pairs), all inside the square less half the padding, for a
// count the skyline packs and one above its limit (shelves only).
void check_packing(size_t n) {
  std::vector<glm::dvec2> sizes(n);
  uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53);
  };
  for (auto& s : sizes) {
    s.x = 0.1 + next();
    s.y = std::min(s.x, 0.05 + next());
  }
  const double padding = 1.0 / 1024;
  const texgraph::scene::RectanglePacking p = texgraph::scene::pack_rectangles(sizes, padding);
  ASSERT_GT(p.scale, 0.0);
  double used = 0;
  std::vector<glm::dvec2> lo(n), hi(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 s = p.turned[i] ? glm::dvec2(sizes[i].y, sizes[i].x) : sizes[i];
    lo[i] = p.position[i], hi[i] = p.position[i] + s * p.scale;
    used += s.x * s.y * p.scale * p.scale;
    EXPECT_GE(lo[i].x, p.padding / 2 - 1e-9) << i;
    EXPECT_GE(lo[i].y, p.padding / 2 - 1e-9) << i;
    EXPECT_LE(hi[i].x, 1 - p.padding / 2 + 1e-9) << i;
    EXPECT_LE(hi[i].y, 1 - p.padding / 2 + 1e-9) << i;
  }
  size_t close = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const double gx = std::max(lo[j].x - hi[i].x, lo[i].x - hi[j].x);
      const double gy = std::max(lo[j].y - hi[i].y, lo[i].y - hi[j].y);
      if (std::max(gx, gy) < p.padding - 1e-9) ++close;
    }
  EXPECT_EQ(close, 0u);
  EXPECT_EQ(p.padding, padding);
  std::cout << n << " rectangles: " << 100 * used << "% of the square\n";
  EXPECT_GT(used, 0.6);
}

TEST(UvPack, ManyRectanglesStayAPaddingApart) {
  check_packing(600);   // skyline
  check_packing(2500);  // shelves only
}
