// tvm-studio [folder] [--frame N] [--screenshot out.png] [--measure folder] [--vr]
// [--vr-seconds N]
// The desktop viewer. With --screenshot it opens the folder, renders the given frame, saves
// the window's pixels and exits (for the README and end-to-end tests). With --measure it
// opens the folder, prints playback and drag-preview figures (performance_probe.h) and exits.
#include <QApplication>
#include <QCommandLineParser>
#include <QEventLoop>
#include <QImage>
#include <QSurfaceFormat>
#include <QTextStream>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "app/gui/main_window.h"
#include "app/gui/performance_probe.h"
#include "app/gui/vr_mode.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_presenter.h"

namespace {

// This VTK's GLEW fails under EGL (Wayland, xcb_egl): force X11 with GLX unless the user
// chose otherwise.
void forceGlx() {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "xcb");
  if (qEnvironmentVariableIsEmpty("QT_XCB_GL_INTEGRATION"))
    qputenv("QT_XCB_GL_INTEGRATION", "xcb_glx");
}

}  // namespace

int main(int argc, char** argv) {
  forceGlx();
  // VTK needs a 3.2 core context; the default format must be set before QApplication.
  QSurfaceFormat::setDefaultFormat(tvm::VtkViewport::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("TVM Studio"));
  QApplication::setOrganizationName(QStringLiteral("TVM Studio"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("Viewer for time-varying mesh sequences (every frame its own mesh)."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("folder"), QStringLiteral("Sequence folder to open."),
                               QStringLiteral("[folder]"));
  const QCommandLineOption frameOption(QStringLiteral("frame"),
                                       QStringLiteral("Show frame N (0-based) after loading."),
                                       QStringLiteral("N"), QStringLiteral("0"));
  const QCommandLineOption screenshotOption(
      QStringLiteral("screenshot"),
      QStringLiteral("Save a screenshot of the window to FILE and exit."), QStringLiteral("FILE"));
  const QCommandLineOption sizeOption(QStringLiteral("size"),
                                      QStringLiteral("Window size, e.g. 1280x800."),
                                      QStringLiteral("WxH"), QStringLiteral("1280x800"));
  const QCommandLineOption measureOption(
      QStringLiteral("measure"),
      QStringLiteral("Open FOLDER, print playback and drag-preview figures and exit."),
      QStringLiteral("FOLDER"));
  const QCommandLineOption vrOption(QStringLiteral("vr"),
                                    QStringLiteral("Start in VR mode (an OpenXR headset)."));
  const QCommandLineOption vrSecondsOption(
      QStringLiteral("vr-seconds"),
      QStringLiteral("With --vr: leave VR mode and exit after N seconds (exit code 1 when VR "
                     "mode could not start)."),
      QStringLiteral("N"));
  parser.addOptions(
      {frameOption, screenshotOption, sizeOption, measureOption, vrOption, vrSecondsOption});
  parser.process(app);

  tvm::MainWindow window;
  const QStringList size = parser.value(sizeOption).split(QLatin1Char('x'));
  if (size.size() == 2 && size[0].toInt() > 0 && size[1].toInt() > 0) {
    window.resize(size[0].toInt(), size[1].toInt());
  }
  const bool screenshot = parser.isSet(screenshotOption);
  const QString folder = parser.positionalArguments().value(0);
  const int frame = parser.value(frameOption).toInt();

  int exitCode = 0;
  if (screenshot) {
    // Errors go to stderr and the exit code, not a dialog nobody will click.
    window.setErrorReporter([&exitCode](const QString&, const QString& message) {
      std::fprintf(stderr, "tvm-studio: %s\n", qPrintable(message));
      exitCode = 1;
    });
  }
  if (parser.isSet(measureOption)) {
    window.setErrorReporter([](const QString&, const QString& message) {
      std::fprintf(stderr, "tvm-studio: %s\n", qPrintable(message));
    });
    window.show();
    QTextStream out(stdout);
    try {
      tvm::measurePerformance(window, parser.value(measureOption), out);
    } catch (const std::exception& error) {
      std::fprintf(stderr, "tvm-studio: %s\n", error.what());
      return 1;
    }
    return 0;
  }
  QObject::connect(&window, &tvm::MainWindow::sequenceLoaded, &window,
                   [&window, frame] { window.model().setCurrentFrame(frame); });
  tvm::VrMode vr(window);
  window.show();
  if (!folder.isEmpty()) window.openFolder(folder);
  if (parser.isSet(vrOption)) {
    if (!folder.isEmpty() && !window.waitUntilReady()) return 1;
    const bool started = vr.setOn(true);
    if (parser.isSet(vrSecondsOption)) {
      if (!started) return 1;
      // A script's check of a real runtime: VR for N seconds, then out cleanly.
      QTimer::singleShot(static_cast<int>(parser.value(vrSecondsOption).toDouble() * 1000), &vr,
                         [&vr] { vr.setOn(false); });
      QObject::connect(&vr.presenter(), &tvm::XrPresenter::ended, &app,
                       [](bool lost) { QApplication::exit(lost ? 1 : 0); });
    }
  }
  if (!screenshot) return app.exec();

  if (folder.isEmpty()) {
    std::fprintf(stderr, "tvm-studio: --screenshot needs a folder\n");
    return 2;
  }
  const bool ready = window.waitUntilReady();
  if (exitCode != 0 || !ready) return exitCode != 0 ? exitCode : 1;
  QEventLoop wait;
  // Let the window lay out and paint once before grabbing it.
  QTimer::singleShot(100, &wait, &QEventLoop::quit);
  wait.exec();
  window.viewport()->grabViewport();
  const QImage image = window.grab().toImage();
  if (!image.save(parser.value(screenshotOption))) {
    std::fprintf(stderr, "tvm-studio: cannot write %s\n",
                 qPrintable(parser.value(screenshotOption)));
    return 1;
  }
  return 0;
}
