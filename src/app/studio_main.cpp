// tvm-studio [folder] [--frame N] [--screenshot out.png] [--size WxH] [--measure folder] [--vr]
// [--vr-seconds N] [--vr-scale auto|true|H]
// The desktop viewer. With --screenshot it opens the folder, renders the given frame, saves
// the window's pixels and exits (for the README and end-to-end tests). With --measure it
// opens the folder, prints playback and drag-preview figures (performance_probe.h) and exits.
#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QEventLoop>
#include <QImage>
#include <QSurfaceFormat>
#include <QTextStream>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "app/gui/main_window.h"
#include "app/gui/performance_probe.h"
#include "app/gui/vr_mode.h"
#include "app/gui/vr_scale_menu.h"
#include "tvm_version.h"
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

// The command line, shared by the full start and the display-free --help/--version path.
struct Options {
  QCommandLineOption frame{QStringLiteral("frame"),
                           QStringLiteral("Show frame N (0-based) after loading."),
                           QStringLiteral("N"), QStringLiteral("0")};
  QCommandLineOption screenshot{QStringLiteral("screenshot"),
                                QStringLiteral("Save a screenshot of the window to FILE and exit."),
                                QStringLiteral("FILE")};
  QCommandLineOption size{QStringLiteral("size"), QStringLiteral("Window size, e.g. 1280x800."),
                          QStringLiteral("WxH"), QStringLiteral("1280x800")};
  QCommandLineOption measure{
      QStringLiteral("measure"),
      QStringLiteral("Open FOLDER, print playback and drag-preview figures and exit."),
      QStringLiteral("FOLDER")};
  QCommandLineOption vr{QStringLiteral("vr"),
                        QStringLiteral("Start in VR mode (an OpenXR headset).")};
  QCommandLineOption vrSeconds{
      QStringLiteral("vr-seconds"),
      QStringLiteral("With --vr: leave VR mode and exit after N seconds (exit code 1 when VR "
                     "mode could not start)."),
      QStringLiteral("N")};
  QCommandLineOption vrScale{
      QStringLiteral("vr-scale"),
      QStringLiteral("How big the scene stands in VR mode for this run: auto, true (units are "
                     "metres) or a height in metres (View > VR scale; not remembered)."),
      QStringLiteral("SCALE")};
};

void describe(QCommandLineParser& parser, const Options& options) {
  QCoreApplication::setApplicationName(QStringLiteral("TVM Studio"));
  QCoreApplication::setOrganizationName(QStringLiteral("TVM Studio"));
  QCoreApplication::setApplicationVersion(QStringLiteral(TVM_VERSION));
  parser.setApplicationDescription(
      QStringLiteral("Viewer for time-varying mesh sequences (every frame its own mesh)."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("folder"), QStringLiteral("Sequence folder to open."),
                               QStringLiteral("[folder]"));
  parser.addOptions({options.frame, options.screenshot, options.size, options.measure, options.vr,
                     options.vrSeconds, options.vrScale});
}

// --help and --version print and exit before a QApplication exists, so they work without a
// display (a shell over ssh, a package check in a chroot).
void answerWithoutDisplay(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--") return;
    if (a == "-h" || a == "--help" || a == "-?" || a == "--help-all" || a == "-v" ||
        a == "--version") {
      QCoreApplication core(argc, argv);
      QCommandLineParser parser;
      const Options options;
      describe(parser, options);
      parser.process(core);  // prints and exits for these options
      return;
    }
  }
}

// --vr: VR mode once the folder is ready; with --vr-seconds, out again after N seconds and
// exit (a script's check of a real runtime). False when the program should exit with 1.
bool startVr(const QCommandLineParser& parser, const Options& options, tvm::MainWindow& window,
             tvm::VrMode& vr, bool hasFolder) {
  if (hasFolder && !window.waitUntilReady()) return false;
  const bool started = vr.setOn(true);
  if (!parser.isSet(options.vrSeconds)) return true;
  if (!started) return false;
  QTimer::singleShot(static_cast<int>(parser.value(options.vrSeconds).toDouble() * 1000), &vr,
                     [&vr] { vr.setOn(false); });
  QObject::connect(&vr.presenter(), &tvm::XrPresenter::ended, qApp,
                   [](bool lost) { QApplication::exit(lost ? 1 : 0); });
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  answerWithoutDisplay(argc, argv);
  forceGlx();
  // VTK needs a 3.2 core context; the default format must be set before QApplication.
  QSurfaceFormat::setDefaultFormat(tvm::VtkViewport::defaultFormat());
  QApplication app(argc, argv);
  QCommandLineParser parser;
  const Options options;
  describe(parser, options);
  parser.process(app);

  tvm::MainWindow window;
  const QStringList size = parser.value(options.size).split(QLatin1Char('x'));
  if (size.size() == 2 && size[0].toInt() > 0 && size[1].toInt() > 0) {
    window.resize(size[0].toInt(), size[1].toInt());
  }
  const bool screenshot = parser.isSet(options.screenshot);
  const QString folder = parser.positionalArguments().value(0);
  const int frame = parser.value(options.frame).toInt();

  int exitCode = 0;
  if (screenshot) {
    // Errors go to stderr and the exit code, not a dialog nobody will click.
    window.setErrorReporter([&exitCode](const QString&, const QString& message) {
      std::fprintf(stderr, "tvm-studio: %s\n", qPrintable(message));
      exitCode = 1;
    });
  }
  if (parser.isSet(options.measure)) {
    window.setErrorReporter([](const QString&, const QString& message) {
      std::fprintf(stderr, "tvm-studio: %s\n", qPrintable(message));
    });
    window.show();
    QTextStream out(stdout);
    try {
      tvm::measurePerformance(window, parser.value(options.measure), out);
    } catch (const std::exception& error) {
      std::fprintf(stderr, "tvm-studio: %s\n", error.what());
      return 1;
    }
    return 0;
  }
  QObject::connect(&window, &tvm::MainWindow::sequenceLoaded, &window,
                   [&window, frame] { window.model().setCurrentFrame(frame); });
  tvm::VrMode vr(window);
  if (parser.isSet(options.vrScale)) {
    const auto scale = tvm::VrScaleMenu::parse(parser.value(options.vrScale));
    if (!scale) {
      std::fprintf(stderr, "tvm-studio: --vr-scale %s: expected auto, true or a height in metres\n",
                   qPrintable(parser.value(options.vrScale)));
      return 2;
    }
    vr.scale().override(*scale);
  }
  window.show();
  if (!folder.isEmpty()) window.openFolder(folder);
  if (parser.isSet(options.vr) && !startVr(parser, options, window, vr, !folder.isEmpty()))
    return 1;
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
  if (!image.save(parser.value(options.screenshot))) {
    std::fprintf(stderr, "tvm-studio: cannot write %s\n",
                 qPrintable(parser.value(options.screenshot)));
    return 1;
  }
  return 0;
}
