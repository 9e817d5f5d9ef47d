#pragma once
// Deterministic hashing and periodic gradient noise for the procedural textures. Everything is a pure
// function of (seed, coordinates), so any texel can be computed by any thread in any order, and the
// textures tile: noise with period P repeats every P lattice cells.
#include <cmath>
#include <cstdint>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::noise {

inline uint64_t mix(uint64_t z) {  // splitmix64 finalizer
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
inline uint64_t hash(uint64_t seed, int64_t a, int64_t b = 0) {
  return mix(seed ^ mix(uint64_t(a) ^ mix(uint64_t(b))));
}
// Uniform in [0, 1).
inline double uniform(uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

// Cheap 32-bit integer hash for lattice points (Chris Wellons' "lowbias32").
inline uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
inline uint32_t lattice(uint32_t seed, int32_t x, int32_t y) {
  return hash32(uint32_t(x) * 0x9E3779B1u + uint32_t(y) * 0x85EBCA77u + seed);
}
inline float unit(uint32_t h) { return float(h >> 8) * (1.f / 16777216.f); }

// Sequential generator for per-stroke parameters.
struct Rng {
  uint64_t state;
  explicit Rng(uint64_t s) : state(mix(s)) {}
  double next() {
    state = mix(state);
    return uniform(state);
  }
  double range(double a, double b) { return a + (b - a) * next(); }
};

inline int32_t ifloor(float x) {
  const int32_t i = int32_t(x);
  return x < float(i) ? i - 1 : i;
}

// 2-D gradient noise (Perlin-style, quintic fade) repeating every px x py cells (powers of two). Range
// about [-1, 1].
inline float gradient(uint32_t seed, float x, float y, int px, int py) {
  // 16 unit gradient directions; the y component is the x table shifted a quarter turn.
  static constexpr float gx[16] = {1.f,  0.9239f,  0.7071f,  0.3827f,  0.f, -0.3827f, -0.7071f, -0.9239f,
                                   -1.f, -0.9239f, -0.7071f, -0.3827f, 0.f, 0.3827f,  0.7071f,  0.9239f};
  const int32_t fx = ifloor(x), fy = ifloor(y);
  const int32_t mx = px - 1, my = py - 1;
  const int32_t ix = fx & mx, iy = fy & my, jx = (fx + 1) & mx, jy = (fy + 1) & my;
  const float dx = x - float(fx), dy = y - float(fy);
  auto g = [&](int32_t cx, int32_t cy, float ox, float oy) {
    const uint32_t h = lattice(seed, cx, cy) >> 28;
    return gx[h] * ox + gx[(h + 4) & 15u] * oy;
  };
  auto fade = [](float t) { return t * t * t * (t * (t * 6.f - 15.f) + 10.f); };
  const float n00 = g(ix, iy, dx, dy), n10 = g(jx, iy, dx - 1.f, dy);
  const float n01 = g(ix, jy, dx, dy - 1.f), n11 = g(jx, jy, dx - 1.f, dy - 1.f);
  const float u = fade(dx), v = fade(dy);
  const float a = n00 + (n10 - n00) * u, b = n01 + (n11 - n01) * u;
  return (a + (b - a) * v) * 1.41421356f;
}

// Fractal sum; u, v in [0, 1) texture space, base frequency fx x fy cells over the texture (powers of two).
inline float fbm(uint32_t seed, float u, float v, int fx, int fy, int octaves, float gain = 0.5f) {
  float sum = 0, amp = 1, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    const int ax = fx << o, ay = fy << o;
    sum += amp * gradient(seed + uint32_t(o) * 7919u, u * float(ax), v * float(ay), ax, ay);
    norm += amp;
    amp *= gain;
  }
  return sum / norm;
}

}  // namespace imaging::noise
TEXGRAPH_END_NAMESPACE  // namespace texgraph
