#pragma once
// The report's pictures of the worst frames for one metric: the frames with the most centers
// beyond the threshold (then the largest value), each drawn with those centers marked and a
// caption naming them. One choice for `tvm inspect --report` and the workstation's export.
#include <vector>

#include "pipeline/model/sequence.h"
#include "pipeline/quality/center_metrics_table.h"
#include "pipeline/quality/frame_summary.h"
#include "pipeline/report/qa_report.h"

namespace tvm::qareport {

std::vector<Thumbnail> worstFrameThumbnails(const Sequence& sequence,
                                            const CenterMetricsTable& table,
                                            const std::vector<FrameSummary>& frames,
                                            CenterMetric metric, double threshold, int count);

}  // namespace tvm::qareport
