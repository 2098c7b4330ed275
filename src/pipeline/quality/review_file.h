#pragma once
// A reviewer's notes and verdict on a tracked sequence, `review.json`: written by the
// workstation's Inspect mode (atomically, with its per-folder state and into every saved
// copy), read by `tvm inspect --report`. Plain JSON a person can read and edit:
//
//   {
//     "format": "tvm-review", "version": 1,
//     "notes": [
//       {"frames": [12, 30],          // first and last frame, inclusive; absent: every frame
//        "centers": [17, 204],        // absent or []: no particular centers
//        "comment": "left hand slides off the ball",
//        "severity": "major",         // info | minor | major | critical
//        "author": "ana", "created": "2025-01-31T14:05:00Z"}   // both optional
//     ],
//     "verdict": {"value": "needs-retracking",   // approved | needs-retracking | rejected
//                 "by": "ana", "at": "2025-01-31T14:20:00Z", "comment": ""}  // or absent
//   }
//
// Frames and centers are numbered from 0 as everywhere. Unknown keys are kept out of the
// model (a newer writer's extras are not an error).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/model/enum_names.h"

namespace tvm {

enum class NoteSeverity { Info, Minor, Major, Critical };
enum class ReviewVerdict { Approved, NeedsRetracking, Rejected };
const EnumNames<NoteSeverity>& noteSeverityNames();    // "info", "minor", "major", "critical"
const EnumNames<ReviewVerdict>& reviewVerdictNames();  // "approved", "needs-retracking", …

struct ReviewNote {
  std::optional<int> firstFrame, lastFrame;  // both or neither
  std::vector<int> centers;
  std::string comment;
  NoteSeverity severity = NoteSeverity::Info;
  std::string author, created;  // may be empty

  bool operator==(const ReviewNote&) const = default;
};

struct Verdict {
  ReviewVerdict value = ReviewVerdict::Approved;
  std::string by, at, comment;  // who, when (ISO 8601), why

  bool operator==(const Verdict&) const = default;
};

struct Review {
  std::vector<ReviewNote> notes;
  std::optional<Verdict> verdict;

  bool operator==(const Review&) const = default;
};

std::string toJsonText(const Review& review);
// Throws Error naming `what` (the file) and the note or key that is not as above.
Review reviewFromJsonText(std::string_view text, const std::string& what);

// Atomic (formats/atomic_file.h). Throws Error naming the file.
void writeReviewFile(const std::filesystem::path& file, const Review& review);
// Throws Error naming the file when it cannot be read or is not a review.
Review readReviewFile(const std::filesystem::path& file);

// The current time as ISO 8601 in UTC ("2025-01-31T14:05:00Z"), for `created` and `at`.
std::string utcTimestamp();

}  // namespace tvm
