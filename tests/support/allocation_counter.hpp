#pragma once
// Counts every heap allocation of the test executable that includes this header:
// interposed malloc/calloc/realloc (Eigen allocates with malloc) and a replaced
// global operator new that goes through them. Include it in exactly one
// translation unit of an executable (it defines those functions). Not usable
// under AddressSanitizer, which owns malloc: the tests that include it are not
// built with RUB_SANITIZE.

#include <atomic>
#include <cstdlib>
#include <new>

namespace rub::testing {
inline std::atomic<long> g_allocations{0};
// Allocations so far.
inline long allocations() { return g_allocations.load(); }
}  // namespace rub::testing

// glibc's own entry points, so that the interposed functions can forward to them.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t size) {
  ++rub::testing::g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++rub::testing::g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++rub::testing::g_allocations;
  return __libc_realloc(p, size);
}
}

void* operator new(std::size_t size) {
  if (void* p = std::malloc(size ? size : 1)) return p;  // counted by malloc
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// glibc's free, not std::free: GCC 12 takes a builtin free() inside operator
// delete for a mismatched new/delete pair (-Wmismatched-new-delete).
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
