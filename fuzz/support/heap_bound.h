#pragma once
// The allocation bound every fuzz target states: while a HeapBound lives, the heap may grow
// by at most `perByte` × the input's size + `fixed` bytes (the peak of the bytes allocated
// and not yet freed, seen through the sanitizer allocator's malloc/free hooks). Going beyond
// it aborts with a report, which libFuzzer records as a crash with the input that did it,
// like any sanitizer finding. A reader that sizes an array by a count it read and did not
// check against the bytes that follow fails here, even when the machine could have held it.
#include <cstddef>

namespace tvm::fuzz {

// Error messages, exception objects, a parser's fixed tables: what any input may cost.
constexpr size_t kFixedBytes = size_t{256} << 10;

class HeapBound {
 public:
  HeapBound(size_t inputSize, size_t perByte, size_t fixed = kFixedBytes);
  ~HeapBound();
  HeapBound(const HeapBound&) = delete;
  HeapBound& operator=(const HeapBound&) = delete;

 private:
  size_t limit_;
};

}  // namespace tvm::fuzz
