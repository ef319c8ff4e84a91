// The probes of loop_probe.hpp. Compiled into the test executable itself
// (an OBJECT library), so these definitions replace the C++ library's
// operator new and interpose glibc's malloc and pthread_mutex_lock for the
// whole process; they count only on threads whose flag is on.
#include "mvip/runtime/testing/loop_probe.hpp"

#include <dlfcn.h>
#include <malloc.h>
#include <pthread.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "mvip/runtime/loop_thread.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {

thread_local bool t_counting = false;
std::atomic<std::uint64_t> g_allocations{0};
std::atomic<std::uint64_t> g_locks{0};
std::atomic<std::uint64_t> g_threads{0};

inline void count_allocation() {
  if (t_counting) g_allocations.fetch_add(1, std::memory_order_relaxed);
}

using LockFn = int (*)(pthread_mutex_t*);
std::atomic<LockFn> g_next_lock{nullptr};
std::atomic<LockFn> g_next_trylock{nullptr};

// The next definition (glibc's), looked up once; no function-local static,
// whose guard could itself end up here.
LockFn next(std::atomic<LockFn>& cache, const char* name) {
  LockFn f = cache.load(std::memory_order_acquire);
  if (f == nullptr) {
    f = reinterpret_cast<LockFn>(::dlsym(RTLD_NEXT, name));
    cache.store(f, std::memory_order_release);
  }
  return f;
}

void on_loop_thread_start() {
  t_counting = true;
  g_threads.fetch_add(1);
}

}  // namespace

extern "C" {
void* malloc(std::size_t n) noexcept {
  count_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) noexcept {
  count_allocation();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) noexcept {
  count_allocation();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  count_allocation();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) noexcept {
  count_allocation();
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) noexcept { __libc_free(p); }

int pthread_mutex_lock(pthread_mutex_t* m) noexcept {
  if (t_counting) g_locks.fetch_add(1, std::memory_order_relaxed);
  return next(g_next_lock, "pthread_mutex_lock")(m);
}
int pthread_mutex_trylock(pthread_mutex_t* m) noexcept {
  if (t_counting) g_locks.fetch_add(1, std::memory_order_relaxed);
  return next(g_next_trylock, "pthread_mutex_trylock")(m);
}
}

void* operator new(std::size_t n) {
  count_allocation();
  if (void* p = __libc_malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  count_allocation();
  return __libc_malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) {
  count_allocation();
  if (void* p = __libc_memalign(static_cast<std::size_t>(a), n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }

namespace mvip::runtime::testing {

LoopProbe::LoopProbe() {
  g_allocations = 0;
  g_locks = 0;
  g_threads = 0;
  set_loop_thread_start_hook(&on_loop_thread_start);
}

LoopProbe::~LoopProbe() { set_loop_thread_start_hook(nullptr); }

ProbeCounts LoopProbe::counts() const { return {g_allocations.load(), g_locks.load(), g_threads.load()}; }

void LoopProbe::count_this_thread(bool on) { t_counting = on; }

}  // namespace mvip::runtime::testing
