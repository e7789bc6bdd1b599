// Counting every heap allocation of the test binary. Normally glibc's malloc family is interposed
// here (operator new, Eigen's aligned_malloc and C code all end in it) and forwards to __libc_*.
// Under AddressSanitizer that interposition would hand ASan's free() blocks it never allocated
// (ASan replaces malloc and free; we would replace only malloc), so the binary died before main;
// there the sanitizer's own allocation hook counts instead (it sees every allocation too).
#include "alloc_counter.hpp"

#include <cerrno>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define IKB_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IKB_ASAN 1
#endif
#endif

namespace {
thread_local bool counting = false;  // constant-initialised TLS: no allocation to reach it
thread_local std::size_t count = 0;
inline void seen() {
  if (counting) ++count;
}
}  // namespace

#ifdef IKB_ASAN
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void on_malloc(const volatile void*, std::size_t) { seen(); }
void on_free(const volatile void*) {}
void install_hook() {
  static const int installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
  (void)installed;
}
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}
namespace {
void install_hook() {}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  seen();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  seen();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  seen();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t align, std::size_t n) {
  seen();
  return __libc_memalign(align, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  seen();
  return __libc_memalign(align, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  seen();
  *out = __libc_memalign(align, n);
  return *out ? 0 : ENOMEM;
}
}
#endif

namespace ikb::test {
void alloc_counter_start() {
  install_hook();
  count = 0;
  counting = true;
}
std::size_t alloc_counter_stop() {
  counting = false;
  return count;
}
}  // namespace ikb::test
