#include "pipeline/formats/natural_order.h"

#include <algorithm>

namespace tvm {

namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// -1, 0 or 1 comparing two digit runs by value, whatever their length (no overflow).
int compareDigitRuns(std::string_view a, std::string_view b) {
  const auto strip = [](std::string_view s) {
    const size_t first = s.find_first_not_of('0');
    return first == std::string_view::npos ? std::string_view() : s.substr(first);
  };
  const std::string_view x = strip(a);
  const std::string_view y = strip(b);
  if (x.size() != y.size()) return x.size() < y.size() ? -1 : 1;
  const int c = x.compare(y);
  return c < 0 ? -1 : (c > 0 ? 1 : 0);
}

// The last digit run of the name without its extension, or empty when there is none.
std::string_view lastNumber(std::string_view name) {
  const size_t dot = name.rfind('.');
  if (dot != std::string_view::npos && dot > 0) name = name.substr(0, dot);
  size_t end = name.size();
  while (end > 0 && !isDigit(name[end - 1]))
    --end;
  size_t begin = end;
  while (begin > 0 && isDigit(name[begin - 1]))
    --begin;
  return name.substr(begin, end - begin);
}

}  // namespace

bool naturalLess(std::string_view a, std::string_view b) {
  size_t i = 0;
  size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (isDigit(a[i]) && isDigit(b[j])) {
      size_t ie = i;
      size_t je = j;
      while (ie < a.size() && isDigit(a[ie]))
        ++ie;
      while (je < b.size() && isDigit(b[je]))
        ++je;
      const int c = compareDigitRuns(a.substr(i, ie - i), b.substr(j, je - j));
      if (c != 0) return c < 0;
      // Same value: the shorter spelling ("2" before "02") keeps the order total.
      if (ie - i != je - j) return ie - i < je - j;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

bool lastNumberLess(std::string_view a, std::string_view b) {
  const std::string_view na = lastNumber(a);
  const std::string_view nb = lastNumber(b);
  if (na.empty() != nb.empty()) return na.empty();
  if (!na.empty()) {
    const int c = compareDigitRuns(na, nb);
    if (c != 0) return c < 0;
  }
  if (naturalLess(a, b)) return true;
  if (naturalLess(b, a)) return false;
  return a < b;
}

void sortByLastNumber(std::vector<std::string>& names) {
  std::stable_sort(names.begin(), names.end(),
                   [](const std::string& a, const std::string& b) { return lastNumberLess(a, b); });
}

}  // namespace tvm
