// GoogleTest main for tests that need real windows: one QApplication for the whole binary,
// created with the OpenGL surface format the viewport needs (before any widget exists).
#include <gtest/gtest.h>

#include <QApplication>
#include <QSurfaceFormat>

#include "widgets/vtk_viewport.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QSurfaceFormat::setDefaultFormat(tvm::VtkViewport::defaultFormat());
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
