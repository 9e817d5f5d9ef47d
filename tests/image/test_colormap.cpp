#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "image/colormap.h"
#include "image/srgb.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {
double dec(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }
}  // namespace

TEST(Colormap, ThesisRampPixelByPixel) {
  // Values 0, 1, 2, 4 with max 4: t = 0 (empty: transparent, no colour), 1/4, 1/2, 1.
  // Display colours (red = t, green = 1 - t, blue = 0), stored decoded to linear light.
  ImageBuffer s(4, 1, 1);
  s.pixels = {0.f, 1.f, 2.f, 4.f};
  const double norm = normalization({&s}, Normalize::Max, 0, 0);
  EXPECT_EQ(norm, 4.0);
  const ImageBuffer d = colormap(s, ColormapName::Thesis, norm, 1);
  ASSERT_EQ(d.channels, 4);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(d.at(0, 0, c), 0.f);
  const double t[] = {0, 0.25, 0.5, 1.0};
  for (int x = 1; x < 4; ++x) {
    EXPECT_NEAR(d.at(x, 0, 0), dec(t[x]), 1e-7) << x;
    EXPECT_NEAR(d.at(x, 0, 1), dec(1 - t[x]), 1e-7) << x;
    EXPECT_EQ(d.at(x, 0, 2), 0.f);
    EXPECT_EQ(d.at(x, 0, 3), 1.f);
  }
  // 8-bit encoding of the stored values gives back red = round(255 v / max): 1/4 -> 64 (63.75), 3/4 -> 191.
  EXPECT_EQ(linear_to_srgb8(d.at(1, 0, 0)), 64);
  EXPECT_EQ(linear_to_srgb8(d.at(1, 0, 1)), 191);
}

TEST(Colormap, EightBitRedIsValueOverMaxForEveryLevel) {
  ImageBuffer s(256, 1, 1);
  for (int k = 0; k < 256; ++k) s.at(k, 0) = float(k);
  const ImageBuffer d = colormap(s, ColormapName::Thesis, 255.0, 2);
  for (int k = 1; k < 256; ++k) {
    EXPECT_EQ(linear_to_srgb8(d.at(k, 0, 0)), k);
    EXPECT_EQ(linear_to_srgb8(d.at(k, 0, 1)), 255 - k);
  }
}

TEST(Colormap, PercentileIsRobustToOneHotTexel) {
  // 100 texels 1..100 plus one at 1e6, and zeros (ignored). Nearest rank of the 99th percentile among the
  // 101 positive texels is ceil(0.99 * 101) = 100 -> the value 100; max would be 1e6.
  ImageBuffer s(20, 10, 1, 0.f);
  for (int i = 0; i < 100; ++i) s.pixels[size_t(i)] = float(i + 1);
  s.pixels[150] = 1e6f;
  EXPECT_EQ(normalization({&s}, Normalize::Max, 0, 0), 1e6);
  EXPECT_EQ(normalization({&s}, Normalize::Percentile, 99.0, 0), 100.0);
  EXPECT_EQ(normalization({&s}, Normalize::Percentile, 100.0, 0), 1e6);
  EXPECT_EQ(normalization({&s}, Normalize::Percentile, 0.0, 0), 1.0);
  EXPECT_EQ(normalization({&s}, Normalize::Fixed, 0, 7.5), 7.5);
  ImageBuffer zero(3, 3, 1, 0.f);
  EXPECT_EQ(normalization({&zero}, Normalize::Percentile, 50, 0), 0.0);
}

TEST(Colormap, PercentileEqualsSortedNearestRankAcrossTiles) {
  std::mt19937 rng(5);
  std::exponential_distribution<float> e(0.3f);
  ImageBuffer a(300, 200, 2), b(100, 100, 2);
  std::vector<float> all;
  for (ImageBuffer* t : {&a, &b})
    for (size_t i = 0; i < t->pixels.size(); ++i) {
      const float v = (i % 3 == 0) ? 0.f : e(rng);
      t->pixels[i] = v;
      if (i % 2 == 0 && v > 0) all.push_back(v);  // channel 0 only
    }
  std::sort(all.begin(), all.end());
  for (double p : {1.0, 50.0, 99.5}) {
    const size_t rank = size_t(std::ceil(p / 100.0 * double(all.size())));
    EXPECT_EQ(normalization({&a, &b}, Normalize::Percentile, p, 0, 2), double(all[rank - 1])) << p;
  }
}

TEST(Colormap, PerceptualMapsMatchPublishedEndpoints) {
  // Endpoints and midpoint of matplotlib's tables (viridis #440154, #21918c, #fde725; inferno #000004,
  // #bc3754, #fcffa4; magma #000004, #b73779, #fcfdbf). The degree-6 fits are off by up to ~5/255 at the
  // ends (a typo in a coefficient would be off by far more).
  struct Ref {
    ColormapName m;
    float t;
    int r, g, b;
  } refs[] = {{ColormapName::Viridis, 0.f, 68, 1, 84},    {ColormapName::Viridis, 0.5f, 33, 145, 140},
              {ColormapName::Viridis, 1.f, 253, 231, 37}, {ColormapName::Inferno, 0.f, 0, 0, 4},
              {ColormapName::Inferno, 0.5f, 188, 55, 84}, {ColormapName::Inferno, 1.f, 252, 255, 164},
              {ColormapName::Magma, 0.f, 0, 0, 4},        {ColormapName::Magma, 0.5f, 183, 55, 121},
              {ColormapName::Magma, 1.f, 252, 253, 191}};
  for (const Ref& r : refs) {
    const auto c = colormap_display(r.m, r.t);
    EXPECT_NEAR(c[0] * 255, r.r, 6) << int(r.m) << " " << r.t;
    EXPECT_NEAR(c[1] * 255, r.g, 6) << int(r.m) << " " << r.t;
    EXPECT_NEAR(c[2] * 255, r.b, 6) << int(r.m) << " " << r.t;
  }
  // Turbo's published degree-5 fit is coarser at the ends (its LUT starts at #30123b and ends at #7a0403).
  const auto t0 = colormap_display(ColormapName::Turbo, 0.f), t1 = colormap_display(ColormapName::Turbo, 1.f);
  EXPECT_NEAR(t0[0], 48 / 255.0, 0.15);
  EXPECT_NEAR(t0[2], 59 / 255.0, 0.15);
  EXPECT_NEAR(t1[0], 122 / 255.0, 0.15);
  EXPECT_NEAR(t1[1], 4 / 255.0, 0.05);
}

// The default graph colours the smoothed histogram but masks it with the raw one: a texel with no contact
// must be (0, 0, 0, 0) even where smoothing spread density into it (docs/graphrun.md: the default outputs).
TEST(Colormap, ContactMaskClearsTexelsWithoutContacts) {
  texgraph::ImageBuffer rgba(2, 1, 4, 0.5f), mask(2, 1, 1, 0.f);
  mask.at(1, 0) = 3.f;  // a contact in texel 1 only
  ASSERT_TRUE(texgraph::imaging::apply_contact_mask(rgba, mask));
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(rgba.at(0, 0, c), 0.f);
    EXPECT_EQ(rgba.at(1, 0, c), 0.5f);
  }
  texgraph::ImageBuffer wrong(3, 1, 1, 1.f);
  EXPECT_FALSE(texgraph::imaging::apply_contact_mask(rgba, wrong));
}
