#pragma once
// How `tvm track --segments N` splits a sequence: N consecutive segments, each tracked on its
// own (its own process, or its own node on a farm) from its own frame-0 sampling, each
// reaching `overlap` frames into the next one so the two samplings can be matched there.
#include <cstddef>
#include <vector>

namespace tvm {

struct SegmentRange {
  size_t first = 0;  // the segment's first frame in the whole sequence
  size_t end = 0;    // one past its last frame
  size_t size() const { return end - first; }
};

// Segment k starts at ⌊k n / N⌋ and ends `overlap` frames after the next one starts (the last
// ends with the sequence). Throws Error when N < 1, overlap < 1 with N > 1, or a segment would
// start fewer than overlap + 1 frames before the next (no frame of its own).
std::vector<SegmentRange> planSegments(size_t frameCount, size_t segments, size_t overlap);

}  // namespace tvm
