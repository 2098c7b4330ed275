#pragma once
// The generated humanoid as an editing session's sequence, with its ground truth: the
// artist tools' tests measure bends, mirrors and grabs against the skeleton, not against the
// editor's own output.
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "pipeline/model/sequence.h"
#include "synth/humanoid_generator.h"

namespace tvm::test {

struct Humanoid {
  synth::SynthSample sample;
  Sequence sequence;
};

// One sample per (clip, frames, vertices, centers), made once.
inline const Humanoid& humanoid(synth::Clip clip, int frames, int vertices, int centers) {
  static std::map<std::tuple<int, int, int, int>, std::unique_ptr<Humanoid>> made;
  auto& slot = made[{static_cast<int>(clip), frames, vertices, centers}];
  if (!slot) {
    synth::SynthOptions o;
    o.clip = clip;
    o.frames = frames;
    o.vertices = vertices;
    o.centers = centers;
    slot = std::make_unique<Humanoid>();
    slot->sample = synth::synthesize(o);
    Sequence& seq = slot->sequence;
    seq.name = std::string(synth::clipName(clip));
    seq.frames.resize(frames);  // filled in place (moving a Frame trips a GCC 12 warning)
    for (int f = 0; f < frames; ++f) {
      seq.frames[f].vertices = slot->sample.meshes[f].vertices;
      seq.frames[f].triangles = slot->sample.meshes[f].triangles;
      seq.frames[f].centers.emplace(slot->sample.centers[f]);
    }
  }
  return *slot;
}

// The bone with the largest ground-truth weight at point p of `frame`, and that weight.
inline std::pair<int, float> dominantBone(const synth::SynthSample& s, int frame,
                                          const Eigen::Vector3f& p) {
  std::vector<float> w;
  s.truth->posed(frame).boneWeights(p, w);
  const auto it = std::max_element(w.begin(), w.end());
  return {static_cast<int>(it - w.begin()), *it};
}

}  // namespace tvm::test
