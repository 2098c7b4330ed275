#include "app/cli/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>

namespace tvm::cli {

namespace {

std::atomic<int> interruptCount{0};

// SIGTERM too: a scheduler's preemption, time limit or `scancel --signal=TERM` stops a run as
// Ctrl-C does, leaving it resumable.
extern "C" void onInterrupt(int number) {
  if (interruptCount.fetch_add(1) >= 1) {
    std::signal(number, SIG_DFL);
    std::raise(number);
  }
}

std::string formatSeconds(double seconds) {
  char text[32];
  const int s = static_cast<int>(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%dh%02dm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(text, sizeof text, "%dm%02ds", s / 60, s % 60);
  return text;
}

std::mutex drawMutex;

}  // namespace

bool interrupted() {
  return interruptCount.load() > 0;
}

ProgressBar::ProgressBar(std::string label, bool quiet)
    : label_(std::move(label)),
      quiet_(quiet),
      interactive_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}

ProgressBar::~ProgressBar() {
  finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

Progress ProgressBar::callback() {
  return [this](double fraction, std::string_view stage) { return update(fraction, stage); };
}

bool ProgressBar::update(double fraction, std::string_view stage) {
  if (interrupted()) return false;
  if (quiet_) return true;
  std::lock_guard lock(drawMutex);
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string eta =
      fraction > 0.01 ? formatSeconds(elapsed * (1.0 - fraction) / fraction) : std::string("?");
  // Short runs stay silent: a bar that flashes for a fraction of a second is only noise.
  if (elapsed < (interactive_ ? 0.5 : 2.0)) return true;
  if (interactive_) {
    if (now - lastDraw_ < std::chrono::milliseconds(100) && fraction < 1.0) return true;
    lastDraw_ = now;
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr, "\r%s [%-*s] %3d%%  %s  ETA %s\033[K", label_.c_str(), width,
                 std::string(static_cast<size_t>(std::clamp(filled, 0, width)), '#').c_str(),
                 static_cast<int>(fraction * 100), std::string(stage).c_str(), eta.c_str());
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == lastDecile_) return true;
    lastDecile_ = decile;
    std::fprintf(stderr, "%s: %3d%%  %s  (%s elapsed, ETA %s)\n", label_.c_str(), decile * 10,
                 std::string(stage).c_str(), formatSeconds(elapsed).c_str(), eta.c_str());
  }
  std::fflush(stderr);
  return true;
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (!quiet_ && interactive_ && lastDraw_ != std::chrono::steady_clock::time_point{}) {
    std::fprintf(stderr, "\n");
  }
}

}  // namespace tvm::cli
