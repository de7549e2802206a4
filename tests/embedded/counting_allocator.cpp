// Counting operator new / delete and malloc family. malloc & co. forward to glibc's
// __libc_* entry points, which is how glibc documents replacing its allocator in a
// program; under AddressSanitizer its interceptors own malloc, so only the C++ forms are
// replaced there.
#include "tests/embedded/counting_allocator.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define AUV_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AUV_COUNT_MALLOC 0
#endif
#endif
#ifndef AUV_COUNT_MALLOC
#define AUV_COUNT_MALLOC 1
#endif

namespace {

std::atomic<std::size_t> g_news{0};
std::atomic<std::size_t> g_deletes{0};
std::atomic<std::size_t> g_mallocs{0};
std::atomic<std::size_t> g_frees{0};

void* allocate(std::size_t size) {
  ++g_news;
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) {
    std::abort();  // the test never runs out of memory; no exceptions are wanted here
  }
  return p;
}

void* allocate_aligned(std::size_t size, std::align_val_t alignment) {
  ++g_news;
  const auto a = static_cast<std::size_t>(alignment);
  void* p = std::aligned_alloc(a, (size + a - 1) / a * a);
  if (p == nullptr) {
    std::abort();
  }
  return p;
}

void release(void* p) {
  ++g_deletes;
  std::free(p);
}

}  // namespace

namespace auv::test {

AllocationCounts allocation_counts() {
  return {g_news.load(), g_deletes.load(), g_mallocs.load(), g_frees.load()};
}

void reset_allocation_counts() {
  g_news = 0;
  g_deletes = 0;
  g_mallocs = 0;
  g_frees = 0;
}

bool malloc_is_counted() {
  return AUV_COUNT_MALLOC != 0;
}

// The counters must see an allocation, or a zero below would prove nothing.
bool allocation_hooks_are_live() {
  reset_allocation_counts();
  int* volatile p = new int(1);
  delete p;
  void* (*volatile c_alloc)(std::size_t) = &std::malloc;
  void (*volatile c_free)(void*) = &std::free;
  c_free(c_alloc(16));
  const AllocationCounts n = allocation_counts();
  const bool ok =
      n.news >= 1 && n.deletes >= 1 && (!malloc_is_counted() || (n.mallocs >= 1 && n.frees >= 1));
  std::printf("counting hooks: new %zu, delete %zu, malloc %zu, free %zu%s -> %s\n", n.news,
              n.deletes, n.mallocs, n.frees,
              malloc_is_counted() ? "" : " (malloc owned by the sanitizer)",
              ok ? "live" : "NOT LIVE");
  return ok;
}

}  // namespace auv::test

// ---- C++ allocation functions (all replaceable forms) ----------------------------------
void* operator new(std::size_t n) {
  return allocate(n);
}
void* operator new[](std::size_t n) {
  return allocate(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return allocate_aligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocate_aligned(n, a);
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate_aligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate_aligned(n, a);
}
void operator delete(void* p) noexcept {
  release(p);
}
void operator delete[](void* p) noexcept {
  release(p);
}
void operator delete(void* p, std::size_t) noexcept {
  release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  release(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  release(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  release(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  release(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  release(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  release(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  release(p);
}

// ---- C allocation functions ------------------------------------------------------------
#if AUV_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  ++g_mallocs;
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) {
  ++g_mallocs;
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) {
  ++g_mallocs;
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  ++g_mallocs;
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  ++g_mallocs;
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  ++g_mallocs;
  *out = __libc_memalign(alignment, n);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
void free(void* p) {
  if (p != nullptr) {
    ++g_frees;
  }
  __libc_free(p);
}
}
#endif
