#pragma once
// `tvm-studio --measure <folder>`: the workstation's speed in its real window, as the user
// would see it (rendering included): playback frame time and the drag preview's update rate,
// each against a baseline measured in the same run — a repaint of the unchanged scene (what
// drawing alone costs) — so a slower or faster machine shifts both. Mesa's llvmpipe under
// Xvfb at 1280×800 is the reference setting (issue 4: ≥ 30 frames/s for ~10k-vertex frames
// with 1000 centers shown).
#include <QString>
#include <QTextStream>

namespace tvm {

class MainWindow;

struct PerformanceFigures {
  double playbackMs = 0;        // per frame change, translucent mesh + centers (the default)
  double playbackOpaqueMs = 0;  // the same with an opaque mesh
  double playbackNoCentersMs = 0;
  double repaintMs = 0;         // the unchanged scene redrawn: the baseline
  double emptyRepaintMs = 0;    // nothing shown (mesh and centers off): the fixed cost
  double renderMs = 0;          // of which VTK's own render call (the rest is Qt's compositing)
  double playbackRenderMs = 0;  // VTK's render call per frame in the first playback
  // Process CPU time (all threads) per frame of the first playback and of the repaint.
  double playbackCpuMs = 0, repaintCpuMs = 0;
  double playbackGuiCpuMs = 0, repaintGuiCpuMs = 0;  // of the GUI thread alone
  double frameUpdateMs = 0;  // the model → presenters part of a frame change (CPU)
  double dragUpdateMs = 0;   // per drag move: preview + presenters + render
  double previewMs = 0;      // of which the controller's preview (session + centers)
  double bindWaitMs = 0;     // waited for the background surface binding before measuring
  double commitMs = 0;       // release → committed, all frames, on the worker
  double undoMs = 0;
  int frames = 0;
  int vertices = 0;
  int centers = 0;
};

// Opens `folder` in `window` (shown, sized by the caller), measures, prints the figures to
// `out` and returns them; throws Error when the folder does not open or has no centers.
PerformanceFigures measurePerformance(MainWindow& window, const QString& folder, QTextStream& out);

}  // namespace tvm
