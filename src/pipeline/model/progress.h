#pragma once
// Long work reports through a callback; returning false asks the work to stop, and stopped
// work leaves every input and output as it was before the call.
#include <functional>
#include <string_view>

#include "pipeline/model/error.h"

namespace tvm {

using Progress = std::function<bool(double fraction, std::string_view stage)>;

// Thrown by long work when its Progress returned false.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

// Calls `progress` when it is set; throws Cancelled when it asks to stop.
inline void report(const Progress& progress, double fraction, std::string_view stage) {
  if (progress && !progress(fraction, stage)) throw Cancelled();
}

}  // namespace tvm
