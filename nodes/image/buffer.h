#pragma once
// Allocation of large image buffers. A 4K RGBA float image is 268 MB; first-touching it 4 KiB page by
// page costs more than most kernels' arithmetic (measured ~450 ms on the 2-core benchmark VM). The
// vector's storage is reserved, advised as transparent huge pages (2 MiB), then filled, so the fill
// faults in ~130 huge pages instead of ~65000 small ones. Purely a performance hint: results are the same.
#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "image/parallel.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// Empties `v` and reserves storage for n elements. Large storage is advised as huge pages and faulted in
// by all threads of the current arena (one write per 4 KiB page), so the kernel's page zeroing runs in
// parallel instead of inside the vector's single-threaded fill that follows.
template <class T, class A>
void reserve_large(std::vector<T, A>& v, size_t n) {
  constexpr size_t kHuge = size_t(2) << 20;
  std::vector<T, A>().swap(v);
  v.reserve(n);
  const size_t bytes = n * sizeof(T);
  if (bytes < 4 * kHuge) return;
  const uintptr_t a = (reinterpret_cast<uintptr_t>(v.data()) + kHuge - 1) & ~uintptr_t(kHuge - 1);
  const uintptr_t e = (reinterpret_cast<uintptr_t>(v.data()) + bytes) & ~uintptr_t(kHuge - 1);
  if (e > a) madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE);
  // The reserved storage is raw memory from the allocator; bytes written here are overwritten by the fill.
  unsigned char* p = reinterpret_cast<unsigned char*>(v.data());
  parallel_ranges(0, int64_t((bytes + kHuge - 1) / kHuge), 0, 1, [&](int64_t b0, int64_t b1) {
    for (size_t off = size_t(b0) * kHuge; off < std::min(bytes, size_t(b1) * kHuge); off += 4096) p[off] = 0;
  });
}

template <class T, class A>
void assign_large(std::vector<T, A>& v, size_t n, T fill = T()) {
  reserve_large(v, n);
  v.resize(n, fill);
}

inline ImageBuffer make_buffer(int w, int h, int c, float fill = 0.f) {
  ImageBuffer b;
  b.width = w;
  b.height = h;
  b.channels = c;
  assign_large(b.pixels, size_t(w) * size_t(h) * size_t(c), fill);
  return b;
}

// A copy of `src` whose storage is allocated the same way.
inline ImageBuffer copy_buffer(const ImageBuffer& src) {
  ImageBuffer b;
  b.width = src.width;
  b.height = src.height;
  b.channels = src.channels;
  reserve_large(b.pixels, src.pixels.size());
  b.pixels.assign(src.pixels.begin(), src.pixels.end());
  return b;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
