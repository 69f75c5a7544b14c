// SPDX-License-Identifier: MIT
#pragma once
// Test-only (host): proves that code allocates nothing. Include from exactly ONE source file of a
// test executable: it replaces the global operator new/delete with counting versions and, with
// glibc and without ASan, counts malloc/calloc/realloc too. Eigen allocates with malloc, and its
// own run-time check (EIGEN_RUNTIME_NO_MALLOC, defined for every host build) is an eigen_assert
// that NDEBUG builds compile out, so the malloc count is what makes the check hold in Release.
#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "host builds must define EIGEN_RUNTIME_NO_MALLOC"
#endif

namespace fc::testing {
inline std::atomic<std::size_t> g_operator_new_calls{0};
inline std::atomic<std::size_t> g_malloc_calls{0};
}  // namespace fc::testing

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define FC_COUNTS_MALLOC 1
// The executable's definitions take precedence over libc's; glibc exports the real allocator.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  ++fc::testing::g_malloc_calls;
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  ++fc::testing::g_malloc_calls;
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  ++fc::testing::g_malloc_calls;
  return __libc_realloc(p, n);
}
}
#else
#define FC_COUNTS_MALLOC 0
#endif

namespace fc::testing {

inline constexpr bool kCountsMalloc = FC_COUNTS_MALLOC != 0;

// Out of line so that gcc does not pair an inlined free() with a new-expression and warn.
[[gnu::noinline]] inline void* counted_alloc(std::size_t size) noexcept {
  ++g_operator_new_calls;
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] inline void release(void* p) noexcept {
  std::free(p);
}

/// Forbids Eigen heap use while alive and counts every allocation made meanwhile.
class NoAllocationScope {
 public:
  NoAllocationScope() { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoAllocationScope() { Eigen::internal::set_is_malloc_allowed(true); }
  NoAllocationScope(const NoAllocationScope&) = delete;
  NoAllocationScope& operator=(const NoAllocationScope&) = delete;

  std::size_t operator_new_calls() const { return g_operator_new_calls.load() - new_at_start_; }
  std::size_t malloc_calls() const { return g_malloc_calls.load() - malloc_at_start_; }
  /// Allocations of either kind since the scope began.
  std::size_t allocations() const { return operator_new_calls() + malloc_calls(); }

 private:
  std::size_t new_at_start_ = g_operator_new_calls.load();
  std::size_t malloc_at_start_ = g_malloc_calls.load();
};

}  // namespace fc::testing

void* operator new(std::size_t size) {
  if (void* p = fc::testing::counted_alloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return fc::testing::counted_alloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return fc::testing::counted_alloc(size);
}
void operator delete(void* p) noexcept {
  fc::testing::release(p);
}
void operator delete[](void* p) noexcept {
  fc::testing::release(p);
}
void operator delete(void* p, std::size_t) noexcept {
  fc::testing::release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  fc::testing::release(p);
}
