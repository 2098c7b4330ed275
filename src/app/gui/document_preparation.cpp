#include "app/gui/document_preparation.h"

#include <unistd.h>

#include "pipeline/edit/affinity.h"

namespace tvm {

namespace {

// What a bound vertex holds, layout included (bench_edit: ≤ 77 bytes of entries for k = 8,
// ~54 for automatic k, plus its block's share), rounded up.
constexpr double kBoundBytesPerVertex = 96;

size_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? static_cast<size_t>(pages) * static_cast<size_t>(size)
                               : size_t{4} << 30;
}

}  // namespace

void prepareDocument(PreparedDocument& out, const Sequence& sequence,
                     const SessionSettings& settings, const std::filesystem::path& folder,
                     const Progress& progress) {
  report(progress, 0.0, "preparing the editing session");
  out.document = std::make_unique<EditDocument>(
      std::make_unique<EditSession>(Sequence(sequence), settings), folder);
  // Visits every frame: computed here, not on the GUI thread (cached by the session).
  out.spacing = out.document->session().trajectoryAffinity().spacing();
  report(progress, 0.5, "preparing the editing session");
  out.shown = std::make_shared<Sequence>(sequence);
}

size_t defaultBindAheadBudget() {
  return physicalMemoryBytes() / 4;
}

bool bindsAheadWithin(const EditSession& session, size_t budget) {
  long long vertices = 0;
  for (const Frame& f : session.original().frames)
    vertices += f.vertices.rows();
  return static_cast<double>(vertices) * kBoundBytesPerVertex <= static_cast<double>(budget);
}

}  // namespace tvm
