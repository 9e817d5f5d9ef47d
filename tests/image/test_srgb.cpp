#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "image/srgb.h"

using namespace texgraph::imaging;

namespace {
// The IEC 61966-2-1 curves written out here independently of the library.
double enc(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055; }
double dec(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }
long ref_q(float x, int levels) {
  if (!(x > 0.f)) return 0;
  if (x >= 1.f) return levels;
  return std::lround(std::floor(enc(x) * levels + 0.5));
}
}  // namespace

TEST(Srgb, QuantizersRoundExactly) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (int i = 0; i < 200000; ++i) {
    const float x = i % 2 ? u(rng) : u(rng) * 0.01f;
    ASSERT_EQ(linear_to_srgb8(x), ref_q(x, 255)) << x;
    ASSERT_EQ(linear_to_srgb16(x), ref_q(x, 65535)) << x;
  }
  // Around every 8-bit decision point, one float either side.
  for (int k = 0; k < 255; ++k) {
    const float t = float(dec((k + 0.5) / 255.0));
    for (float x : {std::nextafter(t, 0.f), t, std::nextafter(t, 1.f)})
      ASSERT_EQ(linear_to_srgb8(x), ref_q(x, 255)) << k;
  }
  for (int k = 0; k < 65535; ++k) {
    const float t = float(dec((k + 0.5) / 65535.0));
    for (float x : {std::nextafter(t, 0.f), t, std::nextafter(t, 1.f)})
      ASSERT_EQ(linear_to_srgb16(x), ref_q(x, 65535)) << k;
  }
  EXPECT_EQ(linear_to_srgb8(-1.f), 0);
  EXPECT_EQ(linear_to_srgb8(std::nanf("")), 0);
  EXPECT_EQ(linear_to_srgb8(7.f), 255);
  EXPECT_EQ(linear_to_srgb16(1.f), 65535);
}

TEST(Srgb, DecodeTablesAndFastCurves) {
  const float* t8 = srgb8_decode_table();
  for (int k = 0; k < 256; ++k) {
    EXPECT_FLOAT_EQ(t8[k], float(dec(k / 255.0)));
    EXPECT_EQ(linear_to_srgb8(t8[k]), k);  // 8-bit values survive a round trip
  }
  const float* t16 = srgb16_decode_table();
  for (int k = 0; k < 65536; k += 7) EXPECT_EQ(linear_to_srgb16(t16[k]), k);
  double e1 = 0, e2 = 0;
  for (int i = 0; i <= 100000; ++i) {
    const float v = float(i) / 100000.f;
    e1 = std::max(e1, std::abs(double(srgb_to_linear(v)) - dec(v)));
    e2 = std::max(e2, std::abs(double(linear_to_srgb(v)) - enc(v)));
  }
  EXPECT_LT(e1, 1e-7);
  EXPECT_LT(e2, 1e-6);
}
