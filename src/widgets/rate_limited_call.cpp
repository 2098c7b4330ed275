#include "widgets/rate_limited_call.h"

#include <algorithm>

namespace tvm {

RateLimitedCall::RateLimitedCall(int intervalMs, std::function<void()> function, QObject* parent)
    : QObject(parent), intervalMs_(intervalMs), function_(std::move(function)) {
  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, &RateLimitedCall::run);
}

void RateLimitedCall::request() {
  if (timer_.isActive()) return;  // the scheduled run will show this state too
  if (!last_.isValid() || last_.elapsed() >= intervalMs_) {
    run();
    return;
  }
  timer_.start(std::max<qint64>(1, intervalMs_ - last_.elapsed()));
}

void RateLimitedCall::flush() {
  if (timer_.isActive()) run();
}

void RateLimitedCall::run() {
  timer_.stop();
  last_.start();
  function_();
}

}  // namespace tvm
