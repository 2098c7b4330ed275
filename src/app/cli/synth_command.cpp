// `tvm synth`: generate the humanoid sample with ground truth.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "pipeline/model/error.h"
#include "synth/humanoid_generator.h"

namespace tvm::cli {

namespace {

struct SynthArguments {
  std::string folder;
  std::string clip = "walk";
  synth::SynthOptions options;
  bool force = false;
};

void run(const SynthArguments& args) {
  synth::SynthOptions options = args.options;
  const auto clip = synth::parseClip(args.clip);
  if (!clip)
    throw Error("synth: unknown clip '" + args.clip + "' (expected one of " + synth::clipNames() +
                ")");
  options.clip = *clip;
  // Fail before minutes of work, not after.
  synth::checkTarget(args.folder, args.force);

  const auto start = std::chrono::steady_clock::now();
  synth::SynthSample sample;
  {
    ProgressBar bar("synth");
    const Progress progress = bar.callback();
    // One bar: generation 0–90 %, writing the files the rest.
    sample = synth::synthesize(
        options, [&](double f, std::string_view stage) { return progress(0.9 * f, stage); });
    synth::writeSample(sample, args.folder, args.force, [&](double f, std::string_view stage) {
      return progress(0.9 + 0.1 * f, stage);
    });
    bar.finish();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Eigen::Index lo = sample.meshes.front().vertices.rows(), hi = lo;
  for (const Mesh& m : sample.meshes) {
    lo = std::min(lo, m.vertices.rows());
    hi = std::max(hi, m.vertices.rows());
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: clip %s, %d frames at %g fps, %lld–%lld vertices per frame (grid %.4f), "
                "%d centers, seed %llu, %.1f s\n",
                args.folder.c_str(), args.clip.c_str(), options.frames, options.fps,
                static_cast<long long>(lo), static_cast<long long>(hi), sample.spacing,
                options.centers, static_cast<unsigned long long>(options.seed), seconds);
  std::cout << line;
}

}  // namespace

void addSynthCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "synth",
      "Generate a humanoid sample sequence with ground truth (bone transforms per "
      "frame, optionally perfectly tracked centers)");
  auto args = std::make_shared<SynthArguments>();
  synth::SynthOptions& o = args->options;
  command->add_option("folder", args->folder, "Output folder (must not exist, see --force)")
      ->required();
  command->add_option("--clip", args->clip, "Motion: " + synth::clipNames())->capture_default_str();
  command->add_option("--frames", o.frames, "Number of frames")->capture_default_str();
  command->add_option("--fps", o.fps, "Frame rate written to settings.xml")->capture_default_str();
  command->add_option("--vertices", o.vertices, "Approximate vertices per frame")
      ->capture_default_str();
  command->add_option("--centers", o.centers, "Tracked centers per frame (0: none)")
      ->capture_default_str();
  command->add_option("--seed", o.seed, "Seed for centers and defects")->capture_default_str();
  command->add_flag("--open-floor", o.defects.openFloor,
                    "Cut the soles open where the feet touch the floor");
  command->add_option("--holes", o.defects.holes, "Small holes punched into every frame")
      ->capture_default_str();
  command
      ->add_option("--noise", o.defects.noise,
                   "Standard deviation of noise along the normals (units; 1.75 tall)")
      ->capture_default_str();
  command->add_flag("--force", args->force, "Replace the output folder if it exists");
  command->callback([args] { run(*args); });
}

}  // namespace tvm::cli
