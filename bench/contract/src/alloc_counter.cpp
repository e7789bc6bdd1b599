// Counting every heap allocation of the program: glibc's malloc family is interposed here
// (operator new, Eigen's aligned_malloc and C code all end in it) and forwards to __libc_*.
// Under AddressSanitizer, which owns malloc and free, its allocation hook counts instead.
#include "ikb/contract/alloc_counter.hpp"

#include <cerrno>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define IKB_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IKB_ASAN 1
#endif
#endif

#if IKB_ASAN
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, std::size_t),
                                                         void (*)(const volatile void*));
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}
#endif

namespace {
thread_local bool counting = false;  // constant-initialised TLS: no allocation to reach it
thread_local std::size_t count = 0;
inline void seen() {
  if (counting) ++count;
}
}  // namespace

namespace ikb::contract {
void alloc_counter_start() {
  count = 0;
  counting = true;
}
std::size_t alloc_counter_stop() {
  counting = false;
  return count;
}
}  // namespace ikb::contract

#if IKB_ASAN
namespace {
void on_malloc(const volatile void*, std::size_t) { seen(); }
void on_free(const volatile void*) {}
[[maybe_unused]] const int installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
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
