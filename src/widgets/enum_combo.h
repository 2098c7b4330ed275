#pragma once
// Combo boxes that list an enum's values in the order of its table of names
// (pipeline/model/enum_names.h), so a panel spells no name and no index of its own. Items
// show the names, or a label per value when the caller gives one.
#include <QComboBox>
#include <QString>
#include <algorithm>
#include <functional>

#include "pipeline/model/enum_names.h"

namespace tvm {

template <typename E>
void addEnumItems(QComboBox& box, const EnumNames<E>& names,
                  const std::function<QString(E)>& label = {}) {
  for (const EnumName<E>& n : names.names)
    box.addItem(label ? label(n.value)
                      : QString::fromUtf8(n.name.data(), static_cast<qsizetype>(n.name.size())));
}

template <typename E>
int enumIndex(const EnumNames<E>& names, E value) {
  for (size_t i = 0; i < names.names.size(); ++i)
    if (names.names[i].value == value) return static_cast<int>(i);
  return -1;
}

template <typename E>
void setCurrentEnum(QComboBox& box, const EnumNames<E>& names, E value) {
  box.setCurrentIndex(enumIndex(names, value));
}

// The chosen value; the first when nothing is chosen.
template <typename E>
E currentEnum(const QComboBox& box, const EnumNames<E>& names) {
  const int last = static_cast<int>(names.names.size()) - 1;
  return names.names[static_cast<size_t>(std::clamp(box.currentIndex(), 0, last))].value;
}

}  // namespace tvm
