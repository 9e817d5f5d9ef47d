#pragma once
// sRGB transfer function (IEC 61966-2-1) and exact 8/16-bit quantizers.
//
// Colour images inside texgraph hold linear light; files hold sRGB-encoded integers. The quantizers
// return exactly round(levels * encode(x)) (encode evaluated in double), found from precomputed
// decision thresholds instead of a pow() per channel, so writing a 4K RGBA PNG does not cost 50M pow calls.
#include <cstddef>
#include <cstdint>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// Reference curves in double (used to build the tables and by tests).
double srgb_decode(double encoded);  // display value -> linear
double srgb_encode(double linear);   // linear -> display value

// Display value -> linear, |error| < 1e-7 on [0, 1] (table + linear interpolation); exact formula elsewhere.
float srgb_to_linear(float encoded);
// Linear -> display value, |error| < 1e-6 on [0, 1]; exact formula elsewhere. Negative and NaN give 0.
float linear_to_srgb(float linear);

// Exact quantizers of linear values: round(255 * srgb_encode(x)) and round(65535 * srgb_encode(x)),
// clamped to the integer range (NaN -> 0).
uint8_t linear_to_srgb8(float linear);
uint16_t linear_to_srgb16(float linear);

// A row of `pixels` texels of `channels` (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA) quantized: colour channels
// by linear_to_srgb8/16 when `srgb`, alpha and data by quantize8/16 (below). One call per row keeps the
// quantizer's tables in hand, which one call per sample did not.
void quantize_row8(const float* src, uint8_t* dst, size_t pixels, int channels, bool srgb);
void quantize_row16(const float* src, uint16_t* dst, size_t pixels, int channels, bool srgb);

// Decoding tables: table[k] = srgb_decode(k / 255) (256 entries) and srgb_decode(k / 65535) (65536 entries).
const float* srgb8_decode_table();
const float* srgb16_decode_table();

// Plain (data) quantizers: round(levels * clamp(x, 0, 1)).
inline uint8_t quantize8(float x) {
  if (!(x > 0.f)) return 0;
  if (x >= 1.f) return 255;
  return uint8_t(x * 255.f + 0.5f);
}
inline uint16_t quantize16(float x) {
  if (!(x > 0.f)) return 0;
  if (x >= 1.f) return 65535;
  return uint16_t(x * 65535.f + 0.5f);
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
