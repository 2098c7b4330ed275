#include "pipeline/model/content_hash.h"

#include <cstring>

namespace tvm {

namespace {
constexpr uint64_t kPrime = 0x100000001b3ull;
}

ContentHash& ContentHash::add(const void* bytes, size_t size) {
  const auto* p = static_cast<const unsigned char*>(bytes);
  // Words first (8× fewer multiplications than FNV's bytes), the tail byte by byte; the size
  // goes in too, so "ab" + "c" and "a" + "bc" differ.
  size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    uint64_t word;
    std::memcpy(&word, p + i, 8);
    state_ = (state_ ^ word) * kPrime;
    state_ ^= state_ >> 29;
  }
  for (; i < size; ++i)
    state_ = (state_ ^ p[i]) * kPrime;
  state_ = (state_ ^ static_cast<uint64_t>(size)) * kPrime;
  return *this;
}

ContentHash& ContentHash::add(const std::string& text) {
  return add(text.data(), text.size());
}

uint64_t ContentHash::value() const {
  // splitmix64's finalizer: every input bit reaches every output bit.
  uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::string ContentHash::hex() const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(16, '0');
  uint64_t v = value();
  for (int i = 15; i >= 0; --i, v >>= 4)
    out[static_cast<size_t>(i)] = kDigits[v & 15];
  return out;
}

}  // namespace tvm
