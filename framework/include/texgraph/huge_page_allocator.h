#pragma once
// An allocator for large arrays (contacts, texel bakes): blocks of 1 MiB and more are mapped on their
// own, aligned to 2 MiB and marked for transparent huge pages, so first touching them costs one fault
// per 2 MiB instead of one per 4 KiB. On virtual machines with software-managed page tables a 4 KiB
// fault costs about 12 us: writing a fresh 32 MiB array took 100 ms there, against 3 ms on huge pages
// (tests/bench/memory_first_touch.cpp measures both). Smaller blocks, and every block under
// AddressSanitizer (which must see the heap), come from operator new. Results never depend on which.
#include <cstddef>
#include <memory>
#include <new>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

namespace huge_pages {
inline constexpr size_t kMinBytes = size_t(1) << 20;
// Maps `bytes` (rounded up to 2 MiB) aligned to 2 MiB; throws std::bad_alloc. A new mapping is
// zero-filled; a block kept by keep_freed_blocks() is handed out as its last user left it (an allocator
// returns storage, not values: std::vector constructs its elements over it).
void* map(size_t bytes);
void unmap(void* p, size_t bytes);
// Keeps up to `max_bytes` of unmapped blocks for map() to hand out again (0, the default: none), so a
// process that allocates the same large arrays over and over (a watch session re-evaluating a graph)
// does not have the kernel fault in and zero fresh pages each time. Lowering it releases the excess.
void keep_freed_blocks(size_t max_bytes);
size_t kept_bytes();  // what the pool holds now
// False under AddressSanitizer: every block then comes from operator new.
bool enabled();
}  // namespace huge_pages

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(size_t n) {
    if (n > size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    const size_t bytes = n * sizeof(T);
    if (bytes >= huge_pages::kMinBytes && huge_pages::enabled())
      return static_cast<T*>(huge_pages::map(bytes));
    return std::allocator<T>().allocate(n);
  }
  // std::vector passes the n it allocated with, so the size picks the same path.
  void deallocate(T* p, size_t n) noexcept {
    const size_t bytes = n * sizeof(T);
    if (bytes >= huge_pages::kMinBytes && huge_pages::enabled())
      huge_pages::unmap(p, bytes);
    else
      std::allocator<T>().deallocate(p, n);
  }
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) noexcept { return true; }
};

// A std::vector whose large blocks sit on huge pages.
template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
