#pragma once
// The environment of a VR test: the real loader pointed at the test runtime's manifest, the
// core validation layer on (its report in a file the test checks), a script for the runtime
// and a fresh folder for the eye images it reads back.
#include <QString>
#include <QTemporaryDir>
#include <string>

namespace tvm::test {

class XrTestEnvironment {
 public:
  explicit XrTestEnvironment(const std::string& script);
  ~XrTestEnvironment();
  QString output() const { return dir_.path(); }
  QString eyeImage(int frame, int view) const;  // the .ppm the runtime wrote
  // The frames for which the runtime read back both eyes, in order.
  std::vector<int> submittedFrames() const;
  // What the validation layer reported (empty when it found nothing wrong).
  std::string validationReport() const;

 private:
  QTemporaryDir dir_;
};

}  // namespace tvm::test
