#include "image/srgb.h"

#include <bit>
#include <cmath>
#include <limits>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

double srgb_decode(double e) {
  if (e <= 0.04045) return e / 12.92;
  return std::pow((e + 0.055) / 1.055, 2.4);
}

double srgb_encode(double x) {
  if (x <= 0.0031308) return 12.92 * x;
  return 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

namespace {

// srgb_to_linear: uniform table over [0, 1].
constexpr int kDecodeSteps = 4096;

struct DecodeTable {
  float v[kDecodeSteps + 2];
  DecodeTable() {
    for (int i = 0; i <= kDecodeSteps + 1; ++i) v[i] = float(srgb_decode(double(i) / kDecodeSteps));
  }
};

const DecodeTable& decode_table() {
  static const DecodeTable t;
  return t;
}

// linear_to_srgb: a table per float-exponent bucket on [2^-9, 1] (below 0.0031308 the curve is linear).
constexpr int kEncodeMantBits = 8;
constexpr int kEncodeOctaves = 9;
constexpr uint32_t kEncodeLowBits = 0x3B000000u;  // bits of 2^-9

struct EncodeTable {
  std::vector<float> v;  // value at each bucket start, plus one past the end
  EncodeTable() {
    const int n = kEncodeOctaves << kEncodeMantBits;
    v.resize(size_t(n) + 1);
    for (int i = 0; i <= n; ++i) {
      const float x = std::bit_cast<float>(kEncodeLowBits + (uint32_t(i) << (23 - kEncodeMantBits)));
      v[size_t(i)] = float(srgb_encode(x));
    }
  }
};

const EncodeTable& encode_table() {
  static const EncodeTable t;
  return t;
}

// Exact quantizer: bucket table over float bits gives the level at the bucket start; a short forward scan
// over the decision thresholds t[k] = decode((k + 0.5) / levels) finishes the job.
struct Quantizer {
  int levels;
  uint32_t low_bits;  // below this float the answer is 0
  int mant_bits;
  std::vector<float> thresholds;  // levels entries: x >= thresholds[k] means level > k
  std::vector<uint16_t> bucket;   // level at each bucket start

  Quantizer(int lv, int octaves, int mbits) : levels(lv), mant_bits(mbits) {
    low_bits = std::bit_cast<uint32_t>(std::ldexp(1.0f, -octaves));
    thresholds.resize(size_t(levels) + 1);
    thresholds[size_t(levels)] = std::numeric_limits<float>::infinity();  // sentinel for the one-step scan
    for (int k = 0; k < levels; ++k) {
      // The smallest float x with srgb_encode(x) * levels >= k + 0.5, so the scan reproduces rounding in
      // double.
      const double t = srgb_decode((k + 0.5) / levels);
      float f = float(t);
      while (srgb_encode(f) * levels < k + 0.5) f = std::nextafter(f, 2.f);
      while (true) {
        const float p = std::nextafter(f, 0.f);
        if (srgb_encode(p) * levels >= k + 0.5)
          f = p;
        else
          break;
      }
      thresholds[size_t(k)] = f;
    }
    const size_t n = size_t(octaves) << mant_bits;
    bucket.resize(n);
    int k = 0;
    for (size_t i = 0; i < n; ++i) {
      const float x = std::bit_cast<float>(low_bits + (uint32_t(i) << (23 - mant_bits)));
      while (k < levels && x >= thresholds[size_t(k)]) ++k;
      bucket[i] = uint16_t(k);
    }
  }

  // A bucket (relative width 2^-mant_bits) is narrower than one output level everywhere on [2^-octaves, 1)
  // for both configurations used (the level spacing in linear light is smallest near 0, 3e-4 resp. 1.2e-6,
  // and relatively smallest near 1), so at most one threshold lies inside it: one branchless step.
  int operator()(float x) const {
    if (!(x >= std::bit_cast<float>(low_bits))) return 0;  // also NaN
    if (x >= 1.f) return levels;
    const uint32_t bits = std::bit_cast<uint32_t>(x);
    const int k = bucket[(bits - low_bits) >> (23 - mant_bits)];
    return k + int(x >= thresholds[size_t(k)]);
  }
};

const Quantizer& q8() {
  // 13 octaves reach below decode(0.5/255) = 1.5e-4; 8 mantissa bits keep buckets narrower than a level.
  static const Quantizer q(255, 13, 8);
  return q;
}

const Quantizer& q16() {
  static const Quantizer q(65535, 21, 15);
  return q;
}

}  // namespace

float srgb_to_linear(float e) {
  if (e <= 0.04045f) return e <= 0.f ? e / 12.92f : float(double(e) / 12.92);
  if (!(e < 1.f)) return float(srgb_decode(e));
  const DecodeTable& t = decode_table();
  const float p = e * kDecodeSteps;
  const int i = int(p);
  const float f = p - float(i);
  return t.v[i] + (t.v[i + 1] - t.v[i]) * f;
}

float linear_to_srgb(float x) {
  if (!(x > 0.f)) return 0.f;
  if (x <= 0.0031308f) return 12.92f * x;
  if (x >= 1.f) return float(srgb_encode(x));
  const EncodeTable& t = encode_table();
  const uint32_t off = std::bit_cast<uint32_t>(x) - kEncodeLowBits;
  const uint32_t i = off >> (23 - kEncodeMantBits);
  // Within a bucket x is linear in the remaining mantissa bits: they are the interpolation weight.
  const float f =
      float(off & ((1u << (23 - kEncodeMantBits)) - 1u)) * (1.f / float(1u << (23 - kEncodeMantBits)));
  return t.v[i] + (t.v[i + 1] - t.v[i]) * f;
}

uint8_t linear_to_srgb8(float x) { return uint8_t(q8()(x)); }
uint16_t linear_to_srgb16(float x) { return uint16_t(q16()(x)); }

namespace {

// Channels and encoding as template parameters: the per-sample tests on them leave the loop.
template <int C, bool Srgb, class T, class Q, class Plain>
void quantize_row(const float* src, T* dst, size_t pixels, const Q& q, Plain plain) {
  constexpr int alpha = C == 2 || C == 4 ? C - 1 : -1;
  for (size_t p = 0; p < pixels; ++p, src += C, dst += C)
    for (int c = 0; c < C; ++c) dst[c] = Srgb && c != alpha ? T(q(src[c])) : plain(src[c]);
}

template <class T, class Q, class Plain>
void quantize_row_any(const float* src, T* dst, size_t pixels, int channels, bool srgb, const Q& q,
                      Plain plain) {
  switch (channels * 2 + (srgb ? 1 : 0)) {
    case 2:
      return quantize_row<1, false>(src, dst, pixels, q, plain);
    case 3:
      return quantize_row<1, true>(src, dst, pixels, q, plain);
    case 4:
      return quantize_row<2, false>(src, dst, pixels, q, plain);
    case 5:
      return quantize_row<2, true>(src, dst, pixels, q, plain);
    case 6:
      return quantize_row<3, false>(src, dst, pixels, q, plain);
    case 7:
      return quantize_row<3, true>(src, dst, pixels, q, plain);
    case 8:
      return quantize_row<4, false>(src, dst, pixels, q, plain);
    case 9:
      return quantize_row<4, true>(src, dst, pixels, q, plain);
  }
  const size_t n = pixels * size_t(channels);  // more channels than PNG holds: data only
  for (size_t i = 0; i < n; ++i) dst[i] = plain(src[i]);
}

}  // namespace

void quantize_row8(const float* src, uint8_t* dst, size_t pixels, int channels, bool srgb) {
  quantize_row_any(src, dst, pixels, channels, srgb, q8(), [](float x) { return quantize8(x); });
}

void quantize_row16(const float* src, uint16_t* dst, size_t pixels, int channels, bool srgb) {
  quantize_row_any(src, dst, pixels, channels, srgb, q16(), [](float x) { return quantize16(x); });
}

const float* srgb8_decode_table() {
  static const std::vector<float> t = [] {
    std::vector<float> v(256);
    for (int k = 0; k < 256; ++k) v[size_t(k)] = float(srgb_decode(k / 255.0));
    return v;
  }();
  return t.data();
}

const float* srgb16_decode_table() {
  static const std::vector<float> t = [] {
    std::vector<float> v(65536);
    for (int k = 0; k < 65536; ++k) v[size_t(k)] = float(srgb_decode(k / 65535.0));
    return v;
  }();
  return t.data();
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
