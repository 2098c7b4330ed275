#include "pipeline/edit/edited_vertices.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace tvm {

namespace {

// Sorts entries by vertex, least significant 11 bits first (stable counting passes, as many
// as the largest index needs): linear, where a comparison sort of the thousands of vertices
// an edit writes per frame cost a commit of 250 frames ~20 % of its time.
template <class Entry>
void sortByVertex(std::vector<Entry>& entries) {
  constexpr int kBits = 11;
  constexpr uint32_t kMask = (1u << kBits) - 1;
  uint32_t largest = 0;
  for (const Entry& e : entries)
    largest = std::max(largest, static_cast<uint32_t>(e.vertex));
  thread_local std::vector<Entry> other;
  other.resize(entries.size());
  for (int shift = 0; shift == 0 || (largest >> shift) != 0; shift += kBits) {
    uint32_t start[kMask + 2] = {};
    for (const Entry& e : entries)
      ++start[((static_cast<uint32_t>(e.vertex) >> shift) & kMask) + 1];
    for (uint32_t d = 1; d <= kMask + 1; ++d)
      start[d] += start[d - 1];
    for (const Entry& e : entries)
      other[start[(static_cast<uint32_t>(e.vertex) >> shift) & kMask]++] = e;
    entries.swap(other);
  }
}

}  // namespace

void EditedVertices::prepare(Staged& staged) const {
  if (staged.prepared_) return;
  std::vector<Entry>& written = staged.written_;
  sortByVertex(written);
  staged.prepared_ = true;
  // Rewriting vertices already kept (undo, redo, another stroke over the same region) needs
  // no new memory: install overwrites them where they are.
  auto current = entries_.begin();
  staged.inPlace_ = true;
  for (const Entry& w : written) {
    while (current != entries_.end() && current->vertex < w.vertex)
      ++current;
    if (current == entries_.end() || current->vertex != w.vertex) {
      staged.inPlace_ = false;
      break;
    }
  }
  if (staged.inPlace_) return;
  std::vector<Entry>& merged = staged.merged_;
  merged.clear();
  merged.reserve(entries_.size() + written.size());
  // A written vertex replaces its current entry.
  current = entries_.begin();
  for (const Entry& w : written) {
    while (current != entries_.end() && current->vertex < w.vertex)
      merged.push_back(*current++);
    if (current != entries_.end() && current->vertex == w.vertex) ++current;
    merged.push_back(w);
  }
  merged.insert(merged.end(), current, entries_.end());
  // The staged list is not needed any more: give its memory back for the next frame's.
  std::vector<Entry>().swap(written);
}

void EditedVertices::install(Staged& staged) {
  prepare(staged);
  if (staged.inPlace_) {
    auto current = entries_.begin();
    for (const Entry& w : staged.written_) {
      while (current->vertex < w.vertex)
        ++current;
      *current = w;
    }
    staged.written_ = {};
  } else {
    entries_.swap(staged.merged_);
    staged.merged_ = {};
  }
  staged.prepared_ = false;
}

Points EditedVertices::current(const Points& original) const {
  Points out = original;
  for (const Entry& e : entries_)
    for (int a = 0; a < 3; ++a)
      out(e.vertex, a) = e.position[a];
  return out;
}

}  // namespace tvm
