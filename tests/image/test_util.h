#pragma once
// Helpers for the image tests: deterministic random images and naive references written independently
// of the kernels under test.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace testing {

inline ImageBuffer random_image(int w, int h, int c, uint32_t seed, bool integers = false,
                                float zero_fraction = 0.f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  ImageBuffer b(w, h, c);
  for (float& v : b.pixels) {
    if (u(rng) < zero_fraction) {
      v = 0.f;
      continue;
    }
    v = integers ? float(int(u(rng) * 20.f)) : u(rng) * 3.f - 0.5f;
  }
  return b;
}

// Reference edge mapping written by enumeration rather than arithmetic: the padded row for "mirror" is
// ... 2 1 0 | 0 1 2 ... n-1 | n-1 n-2 ..., for "wrap" the row repeats; "clamp" extends the border.
// mode: 0 clamp, 1 zero, 2 mirror, 3 wrap. Returns -1 for zero padding.
inline int ref_index(int i, int n, int mode) {
  if (i >= 0 && i < n) return i;
  if (mode == 0) return i < 0 ? 0 : n - 1;
  if (mode == 1) return -1;
  if (mode == 3) {
    while (i < 0) i += n;
    while (i >= n) i -= n;
    return i;
  }
  // Walk from the border, bouncing with the border texel repeated.
  int pos = i < 0 ? 0 : n - 1, dir = i < 0 ? 1 : -1;
  int steps = i < 0 ? -i - 1 : i - n;
  while (steps-- > 0) {
    const int next = pos + dir;
    if (next < 0 || next >= n)
      dir = -dir;  // repeat the border texel, then turn
    else
      pos = next;
  }
  return pos;
}

// Naive box mean in double (islands: optional id map, mean over texels of the centre's island).
inline ImageBuffer naive_box(const ImageBuffer& s, int r, int mode,
                             const std::vector<int32_t>* ids = nullptr) {
  ImageBuffer d(s.width, s.height, s.channels);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const int32_t centre = ids ? (*ids)[size_t(y) * size_t(s.width) + size_t(x)] : 0;
      for (int c = 0; c < s.channels; ++c) {
        if (ids && centre < 0) {
          d.at(x, y, c) = s.at(x, y, c);
          continue;
        }
        double sum = 0, count = 0;
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            const int yy = ref_index(y + dy, s.height, mode), xx = ref_index(x + dx, s.width, mode);
            if (ids) {
              if (yy < 0 || xx < 0 || (*ids)[size_t(yy) * size_t(s.width) + size_t(xx)] != centre) continue;
              count += 1;
            } else {
              count += 1;
              if (yy < 0 || xx < 0) continue;
            }
            sum += s.at(xx, yy, c);
          }
        d.at(x, y, c) = float(sum / count);
      }
    }
  return d;
}

inline float max_rel_diff(const ImageBuffer& a, const ImageBuffer& b) {
  float m = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    m = std::max(m, std::abs(a.pixels[i] - b.pixels[i]) / std::max(1.f, std::abs(b.pixels[i])));
  return m;
}

}  // namespace testing
TEXGRAPH_END_NAMESPACE  // namespace texgraph
