// Replacement global allocation functions ([replacement.functions]) that count per thread.
// They live in the same object file as AllocCounter, so a test that uses the counter always
// links them in, ahead of libstdc++'s.
#include <mint/alloc_counter.hpp>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
// Plain thread_local integers: constant-initialized, so touching them never allocates.
thread_local bool counting = false;
thread_local std::uint64_t allocations = 0;
thread_local std::uint64_t frees = 0;

void* allocate(std::size_t size) noexcept {
  if (counting) ++allocations;
  return std::malloc(size == 0 ? 1 : size);
}

void* allocate_aligned(std::size_t size, std::align_val_t alignment) noexcept {
  if (counting) ++allocations;
  std::size_t a = static_cast<std::size_t>(alignment);
  if (a < sizeof(void*)) a = sizeof(void*);
  void* p = nullptr;
  if (posix_memalign(&p, a, size == 0 ? 1 : size) != 0) return nullptr;
  return p;
}

void release(void* p) noexcept {
  if (!p) return;
  if (counting) ++frees;
  std::free(p);
}

void* allocate_or_throw(std::size_t size) {
  void* p = allocate(size);
  if (!p) throw std::bad_alloc();
  return p;
}

void* allocate_aligned_or_throw(std::size_t size, std::align_val_t alignment) {
  void* p = allocate_aligned(size, alignment);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

namespace mint::testing {
void AllocCounter::start() noexcept {
  allocations = 0;
  frees = 0;
  counting = true;
}
void AllocCounter::stop() noexcept { counting = false; }
std::uint64_t AllocCounter::count() noexcept { return allocations; }
std::uint64_t AllocCounter::deallocations() noexcept { return frees; }
bool AllocCounter::active() noexcept { return counting; }
}  // namespace mint::testing

void* operator new(std::size_t size) { return allocate_or_throw(size); }
void* operator new[](std::size_t size) { return allocate_or_throw(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) { return allocate_aligned_or_throw(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocate_aligned_or_throw(size, a); }
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate_aligned(size, a);
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate_aligned(size, a);
}

void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
