// GoogleTest main for tests that need real windows: one QApplication for the whole binary,
// created with the OpenGL surface format the viewport needs (before any widget exists).
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <cstdlib>

#include "widgets/vtk_viewport.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests (ctest's discovery) needs no window, so it works without a display.
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  // The same platform choice as tvm-studio: xcb with GLX (this VTK's GLEW fails on EGL).
  setenv("QT_QPA_PLATFORM", "xcb", 0);
  setenv("QT_XCB_GL_INTEGRATION", "xcb_glx", 0);
  QSurfaceFormat::setDefaultFormat(tvm::VtkViewport::defaultFormat());
  QApplication app(argc, argv);
  // Settings the windows write (layout, recent folders) go to a test location, never to the
  // user's own.
  QStandardPaths::setTestModeEnabled(true);
  QApplication::setOrganizationName(QStringLiteral("TVM Studio tests"));
  QSettings().clear();
  return RUN_ALL_TESTS();
}
