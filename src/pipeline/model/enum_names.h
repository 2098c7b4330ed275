#pragma once
// One table of names per enum that is written as text (command line, JSON files, GUI lists,
// history rows): toString and parsing read the same table, so a name is spelled once. A
// table may list aliases, older names that still parse (files written before a rename) but
// are never written.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "pipeline/model/error.h"

namespace tvm {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

template <typename E>
struct EnumNames {
  std::string_view what;                 // what the names name, for messages: "carry method"
  std::span<const EnumName<E>> names;    // one per value, in the order lists show them
  std::span<const EnumName<E>> aliases;  // read, never written

  // The value's name; empty for a value the table does not list (a programmer error).
  constexpr std::string_view name(E value) const {
    for (const EnumName<E>& n : names)
      if (n.value == value) return n.name;
    return {};
  }
  std::optional<E> find(std::string_view text) const {
    for (const auto& list : {names, aliases})
      for (const EnumName<E>& n : list)
        if (n.name == text) return n.value;
    return std::nullopt;
  }
  // "a, b or c": the written names, for messages and help texts.
  std::string expected() const {
    std::string list;
    for (size_t i = 0; i < names.size(); ++i) {
      if (i > 0) list += i + 1 == names.size() ? " or " : ", ";
      list += names[i].name;
    }
    return list;
  }
  // Throws Error naming the text and the expected names: "unknown carry method 'x'
  // (expected chained-kabsch or rigid)".
  E parse(std::string_view text) const {
    if (const std::optional<E> value = find(text)) return *value;
    throw Error("unknown " + std::string(what) + " '" + std::string(text) + "' (expected " +
                expected() + ")");
  }
};

}  // namespace tvm
