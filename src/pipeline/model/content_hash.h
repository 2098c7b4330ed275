#pragma once
// A 64-bit hash of bytes (FNV-1a's constants over 8-byte words, then a final mix), to key a
// cache file by the content it was computed from: equal content, equal hash, on every machine
// of one byte order. Not cryptographic; a cache keyed by it also checks sizes.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace tvm {

class ContentHash {
 public:
  ContentHash& add(const void* bytes, size_t size);
  template <typename T>
  ContentHash& add(std::span<const T> values) {
    return add(values.data(), values.size_bytes());
  }
  ContentHash& add(uint64_t value) { return add(&value, sizeof value); }
  ContentHash& add(double value) { return add(&value, sizeof value); }
  ContentHash& add(const std::string& text);
  uint64_t value() const;
  // 16 lowercase hex digits.
  std::string hex() const;

 private:
  uint64_t state_ = 0xcbf29ce484222325ull;
};

}  // namespace tvm
