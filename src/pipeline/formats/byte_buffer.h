#pragma once
// Little-endian binary records for the project's own cache files: values appended to a
// string and read back in order, the reader checking every length against the bytes left, so
// a short or damaged file is an Error, never a read past the end.
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "pipeline/model/error.h"

namespace tvm {

static_assert(std::endian::native == std::endian::little, "the cache files are little-endian");

class ByteWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <typename T>
  void putAll(std::span<const T> values) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
  }
  void putText(std::string_view text) { bytes_.append(text); }
  const std::string& bytes() const { return bytes_; }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  // `what` names the file in messages.
  ByteReader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  template <typename T>
  T get() {
    T value;
    take(&value, sizeof(T));
    return value;
  }
  template <typename T>
  void getAll(std::span<T> out) {
    static_assert(std::is_trivially_copyable_v<T>);
    take(out.data(), out.size_bytes());
  }
  std::string_view getText(size_t size) {
    need(size);
    const std::string_view out = bytes_.substr(at_, size);
    at_ += size;
    return out;
  }
  size_t offset() const { return at_; }
  size_t left() const { return bytes_.size() - at_; }
  // Throws Error unless `size` more bytes are there.
  void need(size_t size) const {
    if (size > left())
      throw Error(what_ + ": ends at byte " + std::to_string(bytes_.size()) + ", expected " +
                  std::to_string(size) + " more bytes at byte " + std::to_string(at_));
  }

 private:
  void take(void* out, size_t size) {
    need(size);
    std::memcpy(out, bytes_.data() + at_, size);
    at_ += size;
  }
  std::string_view bytes_;
  std::string what_;
  size_t at_ = 0;
};

}  // namespace tvm
