#pragma once
// A progress bar with ETA on stderr for long CLI runs, and Ctrl-C as a clean cancel: the
// first SIGINT makes the Progress callback return false, so the work stops and leaves its
// state as it was; a second one kills the process.
#include <chrono>
#include <string>
#include <string_view>

#include "pipeline/model/progress.h"

namespace tvm::cli {

class ProgressBar {
 public:
  // `quiet` draws nothing (for --json output) but still honours Ctrl-C.
  explicit ProgressBar(std::string label, bool quiet = false);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // The callback to hand to pipeline calls.
  Progress callback();
  // Ends the bar's line.
  void finish();

 private:
  bool update(double fraction, std::string_view stage);

  std::string label_;
  bool quiet_;
  bool interactive_;  // stderr is a terminal: redraw one line; otherwise print every 10 %
  bool finished_ = false;
  int lastDecile_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

// True once Ctrl-C was pressed while a ProgressBar was alive.
bool interrupted();

}  // namespace tvm::cli
