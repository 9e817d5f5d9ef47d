// HugePageAllocator: large blocks are mapped on 2 MiB boundaries (so the kernel can back them with huge
// pages), small ones come from operator new, and a vector using it behaves like any std::vector.
#include "texgraph/huge_page_allocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>

using texgraph::HugePageAllocator;
using texgraph::HugePageVector;

namespace {
bool on_2mib_boundary(const void* p) { return reinterpret_cast<uintptr_t>(p) % (uintptr_t(2) << 20) == 0; }
}  // namespace

TEST(HugePageAllocator, LargeBlocksStartOnA2MiBBoundaryAndAreZeroFilled) {
  if (!texgraph::huge_pages::enabled()) GTEST_SKIP() << "built with AddressSanitizer: operator new only";
  HugePageAllocator<float> a;
  for (size_t bytes : {size_t(1) << 20, (size_t(3) << 20) + 12, size_t(64) << 20}) {
    const size_t n = bytes / sizeof(float);
    float* p = a.allocate(n);
    EXPECT_TRUE(on_2mib_boundary(p)) << bytes;
    size_t nonzero = 0;
    for (size_t i = 0; i < n; i += 1021) nonzero += p[i] != 0.f;
    EXPECT_EQ(nonzero, 0u);
    p[n - 1] = 1.f;  // the whole requested range is writable
    a.deallocate(p, n);
  }
}

TEST(HugePageAllocator, SmallBlocksComeFromOperatorNew) {
  HugePageAllocator<double> a;
  double* p = a.allocate(100);
  p[99] = 2.0;
  EXPECT_EQ(p[99], 2.0);
  a.deallocate(p, 100);
}

TEST(HugePageAllocator, VectorKeepsItsContentsAcrossTheSmallToLargeThreshold) {
  HugePageVector<uint32_t> v;
  const size_t n = (size_t(5) << 20) / sizeof(uint32_t);  // crosses 1 MiB while growing
  for (size_t i = 0; i < n; ++i) v.push_back(uint32_t(i * 2654435761u));
  size_t wrong = 0;
  for (size_t i = 0; i < n; ++i) wrong += v[i] != uint32_t(i * 2654435761u);
  EXPECT_EQ(wrong, 0u);
  HugePageVector<uint32_t> copy = v;
  EXPECT_EQ(copy, v);
  v.clear();
  v.shrink_to_fit();
  EXPECT_EQ(std::accumulate(copy.begin(), copy.begin() + 4, uint64_t(0)),
            uint64_t(0) + 0u + 2654435761u + uint32_t(2 * 2654435761u) + uint32_t(3 * 2654435761u));
}

// A watch session keeps freed blocks for the next evaluation. A block handed out again holds what its
// last user wrote; a vector over it still holds exactly the values it was given, as over a fresh block.
TEST(HugePageAllocator, KeptBlocksAreHandedOutAgainAndVectorsOverThemHoldTheirOwnValues) {
  if (!texgraph::huge_pages::enabled()) GTEST_SKIP() << "built with AddressSanitizer: operator new only";
  namespace hp = texgraph::huge_pages;
  hp::keep_freed_blocks(size_t(64) << 20);
  const size_t n = ((size_t(3) << 20) + 12) / sizeof(float);  // rounds up to 4 MiB
  const float* block = nullptr;
  {
    HugePageVector<float> dirty(n);
    std::iota(dirty.begin(), dirty.end(), 1.f);
    block = dirty.data();
  }
  EXPECT_EQ(hp::kept_bytes(), size_t(4) << 20);
  {
    HugePageVector<float> zeros(n);  // value-initialised over the dirty block
    EXPECT_EQ(zeros.data(), block);
    EXPECT_EQ(hp::kept_bytes(), 0u);
    EXPECT_EQ(std::count(zeros.begin(), zeros.end(), 0.f), std::ptrdiff_t(n));
  }
  {
    HugePageVector<float> filled(n, 2.5f);
    EXPECT_EQ(filled.data(), block);
    EXPECT_EQ(std::count(filled.begin(), filled.end(), 2.5f), std::ptrdiff_t(n));
  }
  {
    HugePageVector<float> other(n / 2);  // 2 MiB: a block of another size is a new mapping
    EXPECT_NE(other.data(), block);
    EXPECT_EQ(std::count(other.begin(), other.end(), 0.f), std::ptrdiff_t(n / 2));
  }
  EXPECT_EQ(hp::kept_bytes(), size_t(6) << 20);
  hp::keep_freed_blocks(size_t(3) << 20);  // the oldest go first: the 4 MiB block
  EXPECT_EQ(hp::kept_bytes(), size_t(2) << 20);
  hp::keep_freed_blocks(0);
  EXPECT_EQ(hp::kept_bytes(), 0u);
  { HugePageVector<float> gone(n); }
  EXPECT_EQ(hp::kept_bytes(), 0u);  // without a pool, freed blocks are unmapped
}
