#pragma once
// Runs a function at most once per interval: at once when the last run is at least that long
// ago, else once at the end of the interval (calls in between collapse into that one run),
// so the last state is always shown.
//
// Why: in a window with the VTK viewport (a QOpenGLWidget), every flush in which an ordinary
// widget changed makes Qt repaint and re-upload the window image around the viewport (two
// copies of a 4 MB image at 1280×800, plus painting behind the viewport). Playback changes the
// timeline and the status bar on every frame; showing those at ~10 Hz lets the other frames
// flush only the viewport.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <functional>

namespace tvm {

class RateLimitedCall : public QObject {
 public:
  RateLimitedCall(int intervalMs, std::function<void()> function, QObject* parent = nullptr);

  void request();
  // Runs a pending call now (e.g. before reading what it shows).
  void flush();
  // Drops a pending call (the caller shows the state itself).
  void cancel() { timer_.stop(); }
  bool isPending() const { return timer_.isActive(); }

 private:
  void run();

  int intervalMs_;
  std::function<void()> function_;
  QTimer timer_;
  QElapsedTimer last_;
};

}  // namespace tvm
