// No folded surfaces (issue 16 item 8), measured: on bcn (a motion-capture human, 100 frames
// × ~10k vertices, 1000 centers) and the generated humanoid, a chest center dragged sideways
// by 0.5 … 2 brush radii, with and without the no-fold rule. Printed per drag: triangles
// turned by more than 90° (summed over all frames, and the frames with any), how far the
// effector got, and the commit time with the rule against the plain commit measured in the
// same run (the baseline). Turned triangles are counted apart for slivers (quality below
// kDegenerateQuality, fold_guard.h), which turn with almost any motion.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "pipeline/edit/edit_session.h"
#include "pipeline/edit/fold_guard.h"
#include "pipeline/formats/sequence_loader.h"
#include "synth/humanoid_generator.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Run {
  long turned = 0;  // non-degenerate triangles (quality ≥ kDegenerateQuality)
  int framesWithFolds = 0;
  long slivers = 0;  // the others
  double seconds = 0;
  float effector = 0;  // share of the drag the effector got
  int steps = 1;
};

Run drag(const tvm::Sequence& seq, int effector, const Eigen::Vector3f& by, double radius,
         bool noFold) {
  tvm::EditSession session(seq);
  tvm::Stroke s;
  s.operation = tvm::TranslateCenter{effector, by};
  s.brush.falloff = tvm::Falloff::gaussianRadius(radius);
  s.brush.noFold = noFold;
  const auto t0 = Clock::now();
  const tvm::EditStep step = session.commit(s);
  Run r;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.steps = step.report.flowSteps;
  r.effector = session.centerState(0).offsets.row(effector).norm() / by.norm();
  for (int f = 0; f < seq.frameCount(); ++f) {
    const tvm::Points after = session.vertices(f);
    const int n = tvm::countTurnedTriangles(seq.frames[f].vertices, after, seq.frames[f].triangles,
                                            90.0, tvm::kDegenerateQuality);
    r.turned += n;
    r.framesWithFolds += n > 0;
    r.slivers +=
        tvm::countTurnedTriangles(seq.frames[f].vertices, after, seq.frames[f].triangles) - n;
  }
  return r;
}

void measure(const char* name, const tvm::Sequence& seq, const Eigen::Vector3f& chest) {
  tvm::EditSession probe(seq);
  const double radius = tvm::defaultBrushRadius(probe.trajectoryAffinity().spacing());
  const tvm::Points c0 = probe.centers(0);
  Eigen::Index effector = 0;
  (c0.rowwise() - chest.transpose()).rowwise().squaredNorm().minCoeff(&effector);
  std::printf("%s: %d frames, center %ld, brush radius %.3f\n", name, seq.frameCount(),
              static_cast<long>(effector), radius);
  for (double share : {0.5, 1.0, 1.5, 2.0}) {
    const Eigen::Vector3f by(static_cast<float>(share * radius), 0, 0);
    const Run plain = drag(seq, static_cast<int>(effector), by, radius, false);
    const Run guarded = drag(seq, static_cast<int>(effector), by, radius, true);
    std::printf(
        "  drag %.1f radii: plain %5ld turned triangles in %3d frames (+%4ld slivers) | no-fold "
        "%3ld in %3d frames (+%3ld slivers), %d steps, effector %.3f of the drag | commit %.2f s "
        "vs plain %.2f s (%.1fx)\n",
        share, plain.turned, plain.framesWithFolds, plain.slivers, guarded.turned,
        guarded.framesWithFolds, guarded.slivers, guarded.steps, guarded.effector, guarded.seconds,
        plain.seconds, plain.seconds > 0 ? guarded.seconds / plain.seconds : 0.0);
  }
}

}  // namespace

int main() {
  const std::filesystem::path bcn = std::filesystem::path(TVM_SHARED_DATA) / "bcn";
  if (std::filesystem::exists(bcn))
    measure("bcn", tvm::loadSequence(bcn), Eigen::Vector3f(0.0f, 1.25f, 0.1f));
  else
    std::printf("bcn: not found at %s, skipped\n", bcn.string().c_str());
  tvm::synth::SynthOptions o;
  o.clip = tvm::synth::Clip::Walk;
  o.frames = 60;
  o.vertices = 10000;
  o.centers = 1000;
  const tvm::synth::SynthSample sample = tvm::synth::synthesize(o);
  tvm::Sequence seq;
  seq.name = "humanoid-walk";
  seq.frames.resize(o.frames);
  for (int f = 0; f < o.frames; ++f) {
    seq.frames[f].vertices = sample.meshes[f].vertices;
    seq.frames[f].triangles = sample.meshes[f].triangles;
    seq.frames[f].centers.emplace(sample.centers[f]);
  }
  measure("humanoid walk", seq, Eigen::Vector3f(0.0f, 1.1f, 0.12f));
  return 0;
}
