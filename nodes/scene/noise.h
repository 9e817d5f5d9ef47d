#pragma once
// Deterministic 1D gradient (Perlin-style) noise with its derivative, seeded: the stand-in for the
// Maya noise node the thesis wired into a joint's rotation. Same seed and x, same value, everywhere.
#include <cstdint>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

struct NoiseSample {
  double value = 0;  // roughly in [-1, 1] (the lattice gradients are in [-1, 1]; scaled by 2)
  double slope = 0;  // d value / dx
};

NoiseSample gradient_noise_1d(double x, uint64_t seed);

// SplitMix64 finalizer: a well-mixed 64-bit hash.
uint64_t mix64(uint64_t x);
// Uniform double in [0, 1) from a hash.
inline double unit_from_hash(uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
