#pragma once
// Hand-written scanning shared by the text parsers (OBJ, OFF, PLY ascii, centers, transforms):
// pointer-based, no allocation, no locale. Internal to src/pipeline/formats.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

// fast_float is the algorithm libstdc++ 12 uses too, but called directly it is ~15% faster
// on OBJ text; std::from_chars is the fallback when the header is absent.
#if __has_include(<fast_float/fast_float.h>)
#include <fast_float/fast_float.h>
#define TVM_FAST_FLOAT 1
#endif

namespace tvm::scan {

// Blank = white space other than the newline, so '\r' of CRLF files is just a blank.
inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}
inline bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

inline const char* skipBlanks(const char* p, const char* end) {
  while (p < end && isBlank(*p))
    ++p;
  return p;
}

inline const char* lineEnd(const char* p, const char* end) {
  const void* nl = std::memchr(p, '\n', static_cast<size_t>(end - p));
  return nl ? static_cast<const char*>(nl) : end;
}

// The start of the line after the one ending at `eol` (its '\n', or `end` when the last line
// has no break): never past `end`, so `end - p` stays a byte count. (One past it, as
// `eol + 1` gave, made that count -1, which size checks read as 2^64 - 1: issue 17.)
inline const char* pastBreak(const char* eol, const char* end) {
  return eol < end ? eol + 1 : end;
}

// The next token (up to a blank or `end`) for error messages.
inline std::string_view tokenAt(const char* p, const char* end) {
  const char* q = p;
  while (q < end && !isBlank(*q) && *q != '\n')
    ++q;
  return {p, static_cast<size_t>(q - p)};
}

// A line for an error message: without its line break, shortened when very long.
inline std::string quote(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n'))
    line.remove_suffix(1);
  std::string text(line.substr(0, 120));
  if (line.size() > 120) text += "...";
  return "'" + text + "'";
}

// Parses a decimal float at p (a leading '+' is accepted, as some writers emit it). Returns
// the end of the number, or nullptr when p holds no number. NaN and infinity parse; callers
// reject them with their own message. Values beyond float range come back as ±inf.
inline const char* parseFloat(const char* p, const char* end, float& out) {
  if (p < end && *p == '+' && p + 1 < end && *(p + 1) != '-') ++p;
#ifdef TVM_FAST_FLOAT
  auto [q, ec] = fast_float::from_chars(p, end, out);
#else
  auto [q, ec] = std::from_chars(p, end, out);
#endif
  if (ec == std::errc()) return q;
  if (ec != std::errc::result_out_of_range) return nullptr;
  // Too large or too small for float: decide through double (tiny values become 0 or a
  // denormal, huge ones infinity, which the caller rejects).
  double wide = 0;
  auto [r, ec2] = std::from_chars(p, end, wide);
  if (ec2 == std::errc::result_out_of_range) {
    // Beyond double as well: the exponent's sign tells overflow from underflow.
    const char* e = p;
    while (e < r && *e != 'e' && *e != 'E')
      ++e;
    const bool tiny = e + 1 < r && e[1] == '-';
    const bool negative = *p == '-';
    out = tiny ? (negative ? -0.0f : 0.0f) : (negative ? -INFINITY : INFINITY);
    return r;
  }
  if (ec2 != std::errc()) return nullptr;
  out = static_cast<float>(wide);
  return r;
}

inline const char* parseDouble(const char* p, const char* end, double& out) {
  if (p < end && *p == '+' && p + 1 < end && *(p + 1) != '-') ++p;
  auto [q, ec] = std::from_chars(p, end, out);
  if (ec == std::errc()) return q;
  return nullptr;
}

// Parses an optionally signed decimal integer. Returns its end or nullptr. Values are
// clamped to ±2^62 so that callers can range-check without overflow; the clamp is applied
// before each step, so `value * 10 + digit` never leaves int64 (it did for 19 digits).
inline const char* parseInt(const char* p, const char* end, int64_t& out) {
  bool negative = false;
  if (p < end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  if (p >= end || !isDigit(*p)) return nullptr;
  constexpr int64_t cap = int64_t{1} << 62;
  int64_t value = 0;
  while (p < end && isDigit(*p)) {
    const int digit = *p - '0';
    value = value > (cap - digit) / 10 ? cap : value * 10 + digit;
    ++p;
  }
  out = negative ? -value : value;
  return p;
}

// Appends the shortest decimal text that reads back as exactly `value`.
inline void appendFloat(std::string& out, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

inline void appendInt(std::string& out, int64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace tvm::scan
