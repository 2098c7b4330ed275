#include "widgets/xr/xr_test_environment.h"

#include <QDir>
#include <QFile>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace tvm::test {

XrTestEnvironment::XrTestEnvironment(const std::string& script) {
  const std::string out = dir_.path().toStdString();
  std::ofstream(out + "/script.txt") << script;
  setenv("XR_RUNTIME_JSON", TVM_XR_TEST_RUNTIME_JSON, 1);
  setenv("XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation", 1);
  setenv("XR_CORE_VALIDATION_EXPORT_TYPE", "text", 1);
  setenv("XR_CORE_VALIDATION_FILE_NAME", (out + "/validation.txt").c_str(), 1);
  setenv("TVM_XR_TEST_SCRIPT", (out + "/script.txt").c_str(), 1);
  setenv("TVM_XR_TEST_OUTPUT", out.c_str(), 1);
}

XrTestEnvironment::~XrTestEnvironment() {
  for (const char* name :
       {"XR_RUNTIME_JSON", "XR_ENABLE_API_LAYERS", "XR_CORE_VALIDATION_EXPORT_TYPE",
        "XR_CORE_VALIDATION_FILE_NAME", "TVM_XR_TEST_SCRIPT", "TVM_XR_TEST_OUTPUT"})
    unsetenv(name);
}

QString XrTestEnvironment::eyeImage(int frame, int view) const {
  return dir_.filePath(
      QStringLiteral("frame_%1_view_%2.ppm").arg(frame, 3, 10, QLatin1Char('0')).arg(view));
}

std::vector<int> XrTestEnvironment::submittedFrames() const {
  std::ifstream log(dir_.filePath(QStringLiteral("frames.log")).toStdString());
  std::set<int> frames;
  int frame = 0, view = 0;
  std::string rest;
  while (log >> frame >> view && std::getline(log, rest))
    if (view == 1) frames.insert(frame);
  return {frames.begin(), frames.end()};
}

std::string XrTestEnvironment::validationReport() const {
  QFile file(dir_.filePath(QStringLiteral("validation.txt")));
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll().toStdString();
}

}  // namespace tvm::test
