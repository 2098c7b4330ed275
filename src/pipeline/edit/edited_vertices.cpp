#include "pipeline/edit/edited_vertices.h"

#include <algorithm>
#include <utility>

namespace tvm {

void EditedVertices::prepare(Staged& staged) const {
  if (staged.prepared_) return;
  std::vector<Entry>& written = staged.written_;
  std::sort(written.begin(), written.end(),
            [](const Entry& a, const Entry& b) { return a.vertex < b.vertex; });
  std::vector<Entry>& merged = staged.merged_;
  merged.clear();
  merged.reserve(entries_.size() + written.size());
  // A written vertex replaces its current entry.
  auto current = entries_.begin();
  for (const Entry& w : written) {
    while (current != entries_.end() && current->vertex < w.vertex)
      merged.push_back(*current++);
    if (current != entries_.end() && current->vertex == w.vertex) ++current;
    merged.push_back(w);
  }
  merged.insert(merged.end(), current, entries_.end());
  // The staged list is not needed any more: give its memory back for the next frame's.
  std::vector<Entry>().swap(written);
  staged.prepared_ = true;
}

void EditedVertices::install(Staged& staged) {
  prepare(staged);
  entries_.swap(staged.merged_);
  staged.merged_ = {};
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
