#pragma once
// The one exception type for user and file errors. Its message names the file, the line or
// frame, and what was expected; the GUI shows it in a dialog, the CLI prints it and exits 1.
#include <stdexcept>
#include <string>

namespace tvm {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tvm
