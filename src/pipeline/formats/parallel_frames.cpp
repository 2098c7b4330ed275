#include "pipeline/formats/parallel_frames.h"

#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include <tbb/parallel_for.h>

namespace tvm {

void forEachFrameInParallel(size_t count, const std::function<void(size_t)>& work,
                            const Progress& progress, std::string_view stage, double from,
                            double to) {
  report(progress, from, stage);
  std::vector<std::exception_ptr> failures(count);
  std::atomic<size_t> done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr progressFailure;
  const std::thread::id caller = std::this_thread::get_id();

  tbb::parallel_for(size_t{0}, count, [&](size_t i) {
    if (stop.load(std::memory_order_relaxed)) return;
    try {
      work(i);
    } catch (...) {
      failures[i] = std::current_exception();
    }
    const size_t finished = done.fetch_add(1) + 1;
    // Only the calling thread talks to the callback, so callers need no locking.
    if (progress && std::this_thread::get_id() == caller) {
      try {
        const double fraction = from + (to - from) * static_cast<double>(finished) / count;
        if (!progress(fraction, stage)) stop = true;
      } catch (...) {
        progressFailure = std::current_exception();
        stop = true;
      }
    }
  });

  if (progressFailure) std::rethrow_exception(progressFailure);
  if (stop) throw Cancelled();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  report(progress, to, stage);
}

}  // namespace tvm
