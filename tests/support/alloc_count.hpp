// Counting replacements of every global operator new and (glibc) malloc/calloc/realloc, and
// countAllocations(body): how many allocations `body` made. Include it first, in exactly one
// translation unit of a test executable of its own. With EIGEN_RUNTIME_NO_MALLOC defined
// (in every TU of the executable), Eigen's runtime no-malloc guard is armed as well; its
// reports (eigen_assert, compiled out in release builds) are redirected to a counter.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <new>

namespace alloc_count {
bool counting = false;          // count only inside the measured window
std::size_t allocations = 0;    // operator new and malloc-family calls seen while counting
std::size_t eigen_refusals = 0; // Eigen heap requests refused by its no-malloc guard
inline void note() noexcept {
  if (counting) {
    ++allocations;
  }
}
}  // namespace alloc_count

#define eigen_assert(x) ((x) ? static_cast<void>(0) : static_cast<void>(++alloc_count::eigen_refusals))

#include <Eigen/Core>

// --- counting replacements ------------------------------------------------------------------
// malloc and friends forward to glibc's internal entry points; sanitizers bring their own
// allocator, so under them only operator new is counted (it is still routed through malloc).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define AUVLOS_TEST_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define AUVLOS_TEST_COUNT_MALLOC 0
#endif
#endif
#if !defined(AUVLOS_TEST_COUNT_MALLOC) && defined(__GLIBC__)
#define AUVLOS_TEST_COUNT_MALLOC 1
#endif
#if !defined(AUVLOS_TEST_COUNT_MALLOC)
#define AUVLOS_TEST_COUNT_MALLOC 0
#endif

#if AUVLOS_TEST_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* malloc(std::size_t size) {
  alloc_count::note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  alloc_count::note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  alloc_count::note();
  return __libc_realloc(p, size);
}
}
#endif

namespace {
void* countedNew(std::size_t size) {
  alloc_count::note();
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) {
    throw std::bad_alloc();
  }
  return p;
}
void* countedNewAligned(std::size_t size, std::align_val_t align) {
  alloc_count::note();
  const std::size_t a = static_cast<std::size_t>(align);
  void* p = std::aligned_alloc(a, (size + a - 1) / a * a);
  if (p == nullptr) {
    throw std::bad_alloc();
  }
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return countedNew(size); }
void* operator new[](std::size_t size) { return countedNew(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  alloc_count::note();
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  alloc_count::note();
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new(std::size_t size, std::align_val_t align) { return countedNewAligned(size, align); }
void* operator new[](std::size_t size, std::align_val_t align) { return countedNewAligned(size, align); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

struct Counts {
  std::size_t allocations{0};
  std::size_t eigen_refusals{0};
};

/// Run `body` with both guards armed; return what they saw.
template <class F>
Counts countAllocations(F&& body) {
  alloc_count::allocations = 0;
  alloc_count::eigen_refusals = 0;
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(false);
#endif
  alloc_count::counting = true;
  body();
  alloc_count::counting = false;
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(true);
#endif
  return Counts{alloc_count::allocations, alloc_count::eigen_refusals};
}
}  // namespace
