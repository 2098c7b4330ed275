#pragma once
// Options whose value is one of an enum's names, read through the pipeline's table of names
// (model/enum_names.h, aliases included), so the command line spells no name itself and a
// wrong value is an error naming the flag and the names it expects.
#include <string>
#include <string_view>

#include "pipeline/model/enum_names.h"

namespace tvm::cli {

// `text` given to `flag` of `command`. Throws Error, e.g. "edit: --carry: unknown carry
// method 'x' (expected chained-kabsch or rigid)".
template <typename E>
E enumOption(std::string_view command, std::string_view flag, const EnumNames<E>& names,
             const std::string& text) {
  try {
    return names.parse(text);
  } catch (const Error& e) {
    throw Error(std::string(command) + ": " + std::string(flag) + ": " + e.what());
  }
}

// The name of `value`, for an option's default.
template <typename E>
std::string enumDefault(const EnumNames<E>& names, E value) {
  return std::string(names.name(value));
}

}  // namespace tvm::cli
