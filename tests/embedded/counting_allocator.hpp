// Counting replacements of the global allocation functions for the no-allocation test:
// every operator new / delete (all forms) and, where no sanitizer owns them, the malloc
// family and free count one call, then allocate as usual.
#pragma once

#include <cstddef>

namespace auv::test {

struct AllocationCounts {
  std::size_t news = 0;     ///< operator new, new[], aligned and nothrow forms
  std::size_t deletes = 0;  ///< operator delete, delete[], sized and aligned forms
  std::size_t mallocs = 0;  ///< malloc, calloc, realloc, memalign, aligned_alloc, posix_memalign
  std::size_t frees = 0;    ///< free
  [[nodiscard]] std::size_t total() const { return news + deletes + mallocs + frees; }
};

/// Counts since the last reset.
[[nodiscard]] AllocationCounts allocation_counts();
void reset_allocation_counts();

/// False where a sanitizer intercepts malloc itself (then only operator new is counted).
[[nodiscard]] bool malloc_is_counted();

/// Allocates through new and malloc and says (and prints) whether the counters saw it:
/// without that, a count of zero would prove nothing.
[[nodiscard]] bool allocation_hooks_are_live();

}  // namespace auv::test
