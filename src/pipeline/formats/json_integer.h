#pragma once
// Integers from JSON that a file gave. nlohmann's get<int>() converts any number: a float
// beyond the type's range (1e30) is undefined behaviour, and an integer beyond it wraps (a
// "center" of 4294967296 became center 0). These take an integral value within the range
// asked for (integral floats such as 3.0 included) and throw Error naming the key and the
// range otherwise. Callers that turn nlohmann's exceptions into Error let this one through.
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/model/error.h"

namespace tvm {

template <typename T>
T jsonInteger(const nlohmann::json& value, std::string_view what,
              T low = std::numeric_limits<T>::min(), T high = std::numeric_limits<T>::max()) {
  static_assert(std::is_integral_v<T> && sizeof(T) <= 8);
  bool fits = false;
  T out{};
  if (value.is_number_unsigned()) {
    const uint64_t u = value.get<uint64_t>();
    fits = (low <= 0 || u >= static_cast<uint64_t>(low)) && u <= static_cast<uint64_t>(high);
    if (fits) out = static_cast<T>(u);
  } else if (value.is_number_integer()) {
    const int64_t i = value.get<int64_t>();
    fits = i < 0 ? low < 0 && i >= static_cast<int64_t>(low)
                 : static_cast<uint64_t>(i) >= static_cast<uint64_t>(std::max<T>(low, 0)) &&
                       static_cast<uint64_t>(i) <= static_cast<uint64_t>(high);
    if (fits) out = static_cast<T>(i);
  } else if (value.is_number_float()) {
    // Compared as doubles before any conversion; 2^63 and 2^64 are exact as doubles, the
    // type's maximum may not be.
    const double d = value.get<double>();
    const double top = std::ldexp(1.0, std::numeric_limits<T>::digits);  // max + 1
    fits = std::isfinite(d) && d == std::trunc(d) && d >= static_cast<double>(low) && d < top;
    if (fits) {
      out = static_cast<T>(d);
      fits = out <= high;
    }
  }
  if (!fits)
    throw Error(std::string(what) + ": expected an integer in [" + std::to_string(low) + ", " +
                std::to_string(high) + "], got " + value.dump());
  return out;
}

// object[key], or `fallback` when the object has no such key (json's value(), checked).
template <typename T>
T jsonIntegerOr(const nlohmann::json& object, const char* key, T fallback,
                T low = std::numeric_limits<T>::min(), T high = std::numeric_limits<T>::max()) {
  if (!object.is_object()) throw Error(std::string(key) + ": expected an object around it");
  const auto it = object.find(key);
  return it == object.end() ? fallback : jsonInteger<T>(*it, key, low, high);
}

template <typename T>
std::vector<T> jsonIntegers(const nlohmann::json& array, std::string_view what,
                            T low = std::numeric_limits<T>::min(),
                            T high = std::numeric_limits<T>::max()) {
  if (!array.is_array()) throw Error(std::string(what) + ": expected an array of integers");
  std::vector<T> out;
  out.reserve(array.size());
  for (const nlohmann::json& value : array)
    out.push_back(jsonInteger<T>(value, what, low, high));
  return out;
}

}  // namespace tvm
