// Under ThreadSanitizer (the tsan preset) TBB runs each thread's parallel loops on that thread.
// Debian's libtbb is not built with TSan, so the hand-over of a task to one of TBB's workers and
// back is invisible to it: every loop body would be reported as racing with the code around the
// loop (hundreds of reports, most with our own files on top, none of them a race). Threads of
// our own — the commit, binding and GUI threads of edit_concurrency_test.cpp — still overlap,
// and those TSan checks. Without TSan this file does nothing.
#include <tbb/global_control.h>

#if defined(__SANITIZE_THREAD__)
namespace {
const tbb::global_control oneThreadPerLoop(tbb::global_control::max_allowed_parallelism, 1);
}  // namespace
#endif
