#include "scene/noise.h"

#include <cmath>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

uint64_t mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

namespace {
double gradient(int64_t i, uint64_t seed) {
  return 2.0 * unit_from_hash(mix64(uint64_t(i) ^ mix64(seed))) - 1.0;
}
}  // namespace

NoiseSample gradient_noise_1d(double x, uint64_t seed) {
  const double fl = std::floor(x);
  const int64_t i = int64_t(fl);
  const double u = x - fl;
  const double g0 = gradient(i, seed), g1 = gradient(i + 1, seed);
  const double a = g0 * u, b = g1 * (u - 1.0);
  // Quintic fade (Perlin 2002): C2 continuous, so the animation curve has no kinks.
  const double f = u * u * u * (u * (u * 6 - 15) + 10);
  const double df = 30 * u * u * (u * (u - 2) + 1);
  NoiseSample s;
  s.value = 2.0 * (a + (b - a) * f);
  s.slope = 2.0 * (g0 + (g1 - g0) * f + (b - a) * df);
  return s;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
