#include "support/heap_bound.h"

#include <sanitizer/allocator_interface.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace tvm::fuzz {

namespace {

std::atomic<bool> active{false};
std::atomic<int64_t> live{0};
std::atomic<int64_t> peak{0};

void onMalloc(const volatile void*, size_t size) {
  if (!active.load(std::memory_order_relaxed)) return;
  const int64_t now = live.fetch_add(static_cast<int64_t>(size)) + static_cast<int64_t>(size);
  int64_t seen = peak.load();
  while (now > seen && !peak.compare_exchange_weak(seen, now)) {
  }
}

// Memory allocated before the bound started (a reader's reused buffer) may be freed under
// it: `live` then goes below zero, which only makes the bound stricter.
void onFree(const volatile void* pointer) {
  if (!pointer || !active.load(std::memory_order_relaxed)) return;
  live.fetch_sub(static_cast<int64_t>(__sanitizer_get_allocated_size(pointer)));
}

void installHooks() {
  static const bool installed = [] {
    if (__sanitizer_install_malloc_and_free_hooks(onMalloc, onFree) == 0) {
      std::fprintf(stderr, "heap bound: cannot install the allocator hooks\n");
      std::abort();
    }
    return true;
  }();
  (void)installed;
}

}  // namespace

HeapBound::HeapBound(size_t inputSize, size_t perByte, size_t fixed)
    : limit_(inputSize * perByte + fixed) {
  installHooks();
  live = 0;
  peak = 0;
  active = true;
}

HeapBound::~HeapBound() {
  active = false;
  if (peak.load() > static_cast<int64_t>(limit_)) {
    std::fprintf(stderr,
                 "heap bound exceeded: the reader's heap grew by %lld bytes at its peak, the "
                 "bound for this input is %zu bytes\n",
                 static_cast<long long>(peak.load()), limit_);
    std::abort();
  }
}

}  // namespace tvm::fuzz
