// Replaces the global allocation functions so that tests can count heap use.
//
// operator new/delete are replaced everywhere. malloc/free/calloc/realloc are
// replaced on glibc (forwarding to glibc's __libc_* entry points), because
// Eigen and C code allocate with malloc, not new. Under AddressSanitizer the C
// functions are left to the sanitizer (it must see every block); the ordinary
// debug and release test runs count them.
#include "alloc_guard.hpp"

#include <cstdlib>
#include <new>

namespace {
std::size_t g_allocations = 0;
std::size_t g_deallocations = 0;
int g_armed = 0;

inline void count_allocation() {
  if (g_armed > 0) ++g_allocations;
}
inline void count_deallocation(const void* p) {
  if (g_armed > 0 && p != nullptr) ++g_deallocations;
}
}  // namespace

namespace sextant::test {

AllocationGuard::AllocationGuard() : allocations_at_start_(g_allocations), deallocations_at_start_(g_deallocations) {
  ++g_armed;
}
AllocationGuard::~AllocationGuard() { --g_armed; }
std::size_t AllocationGuard::allocations() const { return g_allocations - allocations_at_start_; }
std::size_t AllocationGuard::deallocations() const { return g_deallocations - deallocations_at_start_; }
std::size_t counted_allocations() { return g_allocations; }

}  // namespace sextant::test

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count_allocation();
  return __libc_realloc(p, size);
}
void free(void* p) {
  count_deallocation(p);
  __libc_free(p);
}
}
// With malloc replaced, operator new reaches it and is counted there.
#define SEXTANT_NEW_COUNTS_ITSELF 0
#else
#define SEXTANT_NEW_COUNTS_ITSELF 1
#endif

namespace {
void* allocate_or_fail(std::size_t size) {
#if SEXTANT_NEW_COUNTS_ITSELF
  count_allocation();
#endif
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) std::abort();  // tests have no use for bad_alloc
  return p;
}
void release(void* p) {
#if SEXTANT_NEW_COUNTS_ITSELF
  count_deallocation(p);
#endif
  std::free(p);
}
}  // namespace

void* operator new(std::size_t size) { return allocate_or_fail(size); }
void* operator new[](std::size_t size) { return allocate_or_fail(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate_or_fail(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate_or_fail(size); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
