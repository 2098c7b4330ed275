#include "synth/humanoid_generator.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/obj_format.h"
#include "pipeline/formats/settings_xml.h"
#include "pipeline/model/error.h"
#include "pipeline/synth/centers_sampling.h"
#include "pipeline/synth/ground_truth_file.h"
#include "pipeline/synth/json_numbers.h"
#include "pipeline/synth/prop_file.h"
#include "synth/iso_surface.h"

namespace tvm::synth {

namespace fs = std::filesystem;

namespace {

void validate(const SynthOptions& o) {
  auto fail = [](const std::string& what) { throw Error("synth: " + what); };
  if (o.frames < 1 || o.frames > 100000) fail("--frames must be between 1 and 100000");
  if (!(o.fps > 0) || !std::isfinite(o.fps)) fail("--fps must be a positive number");
  if (o.vertices < 200 || o.vertices > 5000000) fail("--vertices must be between 200 and 5000000");
  if (o.centers < 0 || o.centers > 200000) fail("--centers must be between 0 and 200000");
  if (o.defects.holes < 0 || o.defects.holes > 1000) fail("--holes must be between 0 and 1000");
  if (!(o.defects.noise >= 0) || o.defects.noise > 0.05f)
    fail("--noise must be between 0 and 0.05 (scene units, the figure is 1.75 tall)");
  if (!(o.defects.floorHeight >= 0) || o.defects.floorHeight > 0.3f)
    fail("--floor-height must be between 0 and 0.3");
  if (!(o.defects.headCap >= 0) || o.defects.headCap > 0.2f)
    fail("--head-cap must be between 0 and 0.2 (the head is 0.22 tall)");
  if (!(o.defects.occlusion >= 0) || o.defects.occlusion > 0.3f)
    fail("--occlusion must be between 0 and 0.3");
  if (o.defects.debris < 0 || o.defects.debris > 1000) fail("--debris must be between 0 and 1000");
  if (o.defects.nonManifoldEdges < 0 || o.defects.nonManifoldEdges > 1000)
    fail("--non-manifold must be between 0 and 1000");
  if (o.defects.degenerateTriangles < 0 || o.defects.degenerateTriangles > 1000)
    fail("--degenerate must be between 0 and 1000");
}

std::string frameName(int f, const char* extension) {
  char name[32];
  std::snprintf(name, sizeof name, "mesh_%04d.%s", f, extension);
  return name;
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw Error(file.string() + ": cannot write");
}

nlohmann::json parameters(const SynthSample& s) {
  const SynthOptions& o = s.options;
  return {{"generator", "tvm synth"},
          {"version", 1},
          {"clip", std::string(clipName(o.clip))},
          {"frames", o.frames},
          {"fps", o.fps},
          {"vertices", o.vertices},
          {"centers", o.centers},
          {"seed", o.seed},
          {"openFloor", o.defects.openFloor},
          {"floorHeight", decimal(o.defects.floorHeight)},
          {"holes", o.defects.holes},
          {"holeRadius", decimal(2.f * s.spacing)},
          {"noise", decimal(o.defects.noise)},
          {"headCap", decimal(o.defects.headCap)},
          {"occlusion", decimal(o.defects.occlusion)},
          {"debris", o.defects.debris},
          {"nonManifoldEdges", o.defects.nonManifoldEdges},
          {"degenerateTriangles", o.defects.degenerateTriangles},
          {"ball", o.ball},
          {"gridSpacing", decimal(s.spacing)},
          {"blendRadius", decimal(s.truth->body().blendRadius())},
          {"units", "y up, figure 1.75 tall on the floor y = 0, facing +z"},
          {"groundTruth",
           "bones.json: per-frame bone transforms; a point maps between frames with "
           "tvm::synth::mapPoint (bone weights from the body's primitives, linear blend)"},
          {"propGroundTruth",
           o.ball ? "prop.json: the ball's rigid transform per frame and whether the hand holds "
                    "it; centers inside the ball (by volume, about a tenth) follow it"
                  : "none"}};
}

void writeSampleFiles(const SynthSample& sample, const fs::path& target, bool force,
                      const Progress& progress);

}  // namespace

float spacingForVertices(const GroundTruth& truth, int vertices) {
  // Vertex count grows like 1/h² at a fixed shape: two corrections from a coarse guess.
  float h = 0.03f;
  for (int pass = 0; pass < 2; ++pass) {
    const double measured = double(isoSurface(truth, 0, h).vertices.rows());
    h *= static_cast<float>(std::sqrt(measured / vertices));
  }
  return h;
}

SynthSample synthesize(const SynthOptions& options, const Progress& progress) {
  validate(options);
  SynthSample sample;
  sample.options = options;
  auto body = std::make_shared<const Humanoid>();
  std::optional<Prop> ball;
  if (options.ball) ball = dribbledBall(*body, options.clip, options.frames, options.ballMotion);
  sample.truth = std::make_shared<const GroundTruth>(
      body, clipPoses(*body, options.clip, options.frames), std::move(ball));
  const GroundTruth& truth = *sample.truth;
  report(progress, 0.0, "grid spacing");
  sample.spacing = spacingForVertices(truth, options.vertices);

  ScanDefects defects = options.defects;
  defects.holeRadius = 2.f * sample.spacing;
  sample.meshes.resize(options.frames);
  // Batches of frames in parallel; progress (and cancel) between batches on this thread.
  const int batch = 8;
  for (int begin = 0; begin < options.frames; begin += batch) {
    report(progress, 0.9 * begin / options.frames, "surfaces");
    const int end = std::min(options.frames, begin + batch);
    tbb::parallel_for(begin, end, [&](int f) {
      Mesh mesh = isoSurface(truth, f, sample.spacing);
      applyScanDefects(mesh, defects, truth, f, sample.spacing,
                       mixSeed(options.seed) ^ mixSeed(uint64_t(f) + 1));
      sample.meshes[f] = std::move(mesh);
    });
  }
  if (options.centers > 0) {
    report(progress, 0.9, "centers");
    CenterSampling sampling;
    sampling.count = options.centers;
    sampling.seed = options.seed;
    sample.restCenters = sampleRestCenters(truth, sampling);
    sample.centers = trackCenters(truth, sample.restCenters);
  }
  report(progress, 1.0, "done");
  return sample;
}

void checkTarget(const fs::path& target, bool force) {
  if (target.empty()) throw Error("synth: no output folder given");
  const fs::path parent = fs::absolute(target).parent_path();
  if (!fs::is_directory(parent))
    throw Error(target.string() + ": the parent folder " + parent.string() + " does not exist");
  if (fs::exists(target) && !force)
    throw Error(target.string() + ": already exists (use --force to replace it)");
  if (fs::exists(target) && !fs::is_directory(target))
    throw Error(target.string() + ": exists and is not a folder");
}

void writeSample(const SynthSample& sample, const fs::path& target, bool force,
                 const Progress& progress) {
  try {
    writeSampleFiles(sample, target, force, progress);
  } catch (const fs::filesystem_error& e) {
    throw Error(target.string() + ": " + e.what());
  }
}

namespace {

void writeSampleFiles(const SynthSample& sample, const fs::path& target, bool force,
                      const Progress& progress) {
  checkTarget(target, force);
  const fs::path absolute = fs::absolute(target).lexically_normal();
  const fs::path name = absolute.filename();
  // Hidden names beside the target, random and created here (create_directory fails on
  // anything already there, a planted link included), so a write never lands in a folder
  // someone else made.
  std::random_device device;
  fs::path temp, old;
  for (int attempt = 0;; ++attempt) {
    std::string base = ".";
    base += name.string();
    base += ".synth-";
    base += std::to_string(device());
    temp = absolute.parent_path() / (base + ".tmp");
    old = absolute.parent_path() / (base + ".old");
    if (fs::create_directory(temp)) break;  // throws when the parent cannot take it
    if (attempt == 100) throw Error(target.string() + ": no free temporary name beside it");
  }
  try {
    fs::create_directories(temp / "meshes");
    fs::create_directories(temp / "ground_truth");
    const bool centers = !sample.centers.empty();
    if (centers) fs::create_directories(temp / "centers");
    const int frames = static_cast<int>(sample.meshes.size());
    const int batch = 16;
    for (int begin = 0; begin < frames; begin += batch) {
      report(progress, double(begin) / frames, "writing");
      const int end = std::min(frames, begin + batch);
      tbb::parallel_for(begin, end, [&](int f) {
        writeObj(temp / "meshes" / frameName(f, "obj"), sample.meshes[f]);
        if (centers) writeCenters(temp / "centers" / frameName(f, "bin"), sample.centers[f]);
      });
    }
    writeSettingsXml(temp / "settings.xml", sample.options.fps);
    writeText(temp / "ground_truth" / "bones.json", formatBonesJson(*sample.truth));
    if (const Prop* prop = sample.truth->prop())
      writeText(temp / "ground_truth" / "prop.json", formatPropJson(*prop));
    writeText(temp / "ground_truth" / "synth.json", parameters(sample).dump(2) + "\n");
    if (fs::exists(absolute)) fs::rename(absolute, old);
    fs::rename(temp, absolute);
    fs::remove_all(old);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temp, ignored);
    if (fs::exists(old, ignored) && !fs::exists(absolute, ignored))
      fs::rename(old, absolute, ignored);
    throw;
  }
  report(progress, 1.0, "written");
}

}  // namespace

}  // namespace tvm::synth
