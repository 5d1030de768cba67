#include "common/alloc_counter.hpp"

#include <atomic>
#include <cstdlib>

namespace {
std::atomic<std::size_t> g_allocations{0};
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PEDI_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define PEDI_ASAN 1
#endif

#ifdef PEDI_ASAN
// Under ASan, malloc is the sanitizer's; it offers hooks instead of interposition. Declared
// here because GCC does not ship <sanitizer/allocator_interface.h>.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void onMalloc(const volatile void*, size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
void onFree(const volatile void*) {}
struct InstallHooks {
  InstallHooks() { __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree); }
} g_install;
}  // namespace
#else
// glibc: interpose the allocation entry points in the executable; every shared library's calls
// (libpedipulation, libstdc++) resolve to these.
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);

void* malloc(size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t s) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, s);
}
void* realloc(void* p, size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* memalign(size_t a, size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(a, n);
}
void* aligned_alloc(size_t a, size_t n) { return memalign(a, n); }
int posix_memalign(void** out, size_t a, size_t n) {
  void* p = memalign(a, n);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}
#endif

namespace pedi::test {
std::size_t allocationsSoFar() { return g_allocations.load(std::memory_order_relaxed); }
bool allocationCountingAvailable() {
  const std::size_t before = allocationsSoFar();
  void* volatile p = std::malloc(64);
  std::free(p);
  return allocationsSoFar() > before;
}
}  // namespace pedi::test
