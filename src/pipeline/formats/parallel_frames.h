#pragma once
// Per-frame work (parsing, writing) spread over the cores, with the project's progress
// contract kept: the callback runs on the calling thread only, returning false stops the
// remaining frames, and the outcome does not depend on scheduling.
#include <cstddef>
#include <functional>
#include <string_view>

#include "pipeline/model/progress.h"

namespace tvm {

// Runs work(i) for every i in [0, count) in parallel. Throws Cancelled when `progress` asked
// to stop; otherwise, when some work threw, rethrows the exception of the lowest index.
// Progress goes from `from` to `to` as frames finish.
void forEachFrameInParallel(size_t count, const std::function<void(size_t)>& work,
                            const Progress& progress, std::string_view stage, double from = 0.0,
                            double to = 1.0);

}  // namespace tvm
