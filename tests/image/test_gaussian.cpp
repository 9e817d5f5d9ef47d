#include <gtest/gtest.h>

#include <cmath>

#include "image/gaussian_filter.h"
#include "test_util.h"

using namespace texgraph;
using namespace texgraph::imaging;

namespace {
// 2-D Gaussian as a double sum over the full square window, weights exp(-(dx^2+dy^2)/(2 s^2)) normalized over
// the window (the separable product of the 1-D normalized kernels), edges by the reference mapping.
ImageBuffer naive_gauss(const ImageBuffer& s, double sigma, int mode) {
  const int R = int(std::ceil(3 * sigma));
  double norm1 = 0;
  for (int i = -R; i <= R; ++i) norm1 += std::exp(-i * i / (2 * sigma * sigma));
  ImageBuffer d(s.width, s.height, s.channels);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < s.channels; ++c) {
        double acc = 0;
        for (int dy = -R; dy <= R; ++dy)
          for (int dx = -R; dx <= R; ++dx) {
            const int yy = texgraph::testing::ref_index(y + dy, s.height, mode),
                      xx = texgraph::testing::ref_index(x + dx, s.width, mode);
            if (yy < 0 || xx < 0) continue;
            acc += std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma)) / (norm1 * norm1) * s.at(xx, yy, c);
          }
        d.at(x, y, c) = float(acc);
      }
  return d;
}
}  // namespace

TEST(Gaussian, KernelIsNormalized) {
  for (double s : {0.5, 1.0, 3.7}) {
    const auto k = gaussian_kernel(s);
    EXPECT_EQ(k.size(), size_t(2 * int(std::ceil(3 * s)) + 1));
    double t = 0;
    for (float w : k) t += w;
    EXPECT_NEAR(t, 1.0, 1e-6);
    EXPECT_FLOAT_EQ(k[0], k[k.size() - 1]);
  }
  EXPECT_EQ(gaussian_kernel(0).size(), 1u);
}

TEST(Gaussian, EqualsNaiveReferenceForEveryEdgeMode) {
  const ImageBuffer s = texgraph::testing::random_image(17, 11, 2, 4);
  const Edge edges[] = {Edge::Clamp, Edge::Zero, Edge::Mirror, Edge::Wrap};
  for (int m = 0; m < 4; ++m)
    for (double sigma : {0.7, 2.0, 5.0}) {
      const ImageBuffer g = gaussian_filter(s, sigma, edges[m], 2);
      const ImageBuffer r = naive_gauss(s, sigma, m);
      for (size_t i = 0; i < g.pixels.size(); ++i)
        ASSERT_NEAR(g.pixels[i], r.pixels[i], 2e-6) << m << " " << sigma;
    }
}

TEST(Gaussian, IslandAwareNeverBleeds) {
  const int W = 12, H = 5;
  IslandMap m;
  m.width = W;
  m.height = H;
  m.id.assign(W * H, -1);
  ImageBuffer s(W, H, 1, 0.f);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (x < 5) {
        m.id[size_t(y * W + x)] = 0;
        s.at(x, y) = 2.f;
      } else if (x > 5) {
        m.id[size_t(y * W + x)] = 1;
      } else {
        s.at(x, y) = 9.f;
      }
    }
  const ImageBuffer d = gaussian_filter(s, m, 2.0, Edge::Clamp, 2);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < 5; ++x) EXPECT_NEAR(d.at(x, y), 2.f, 1e-6);
    EXPECT_EQ(d.at(5, y), 9.f);
    for (int x = 6; x < W; ++x) EXPECT_EQ(d.at(x, y), 0.f);
  }
}
