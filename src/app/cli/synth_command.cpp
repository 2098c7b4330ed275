// `tvm synth`: generate the humanoid sample with ground truth.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/enum_option.h"
#include "app/cli/progress_bar.h"
#include "pipeline/model/error.h"
#include "synth/capture_preset.h"
#include "synth/humanoid_generator.h"

namespace tvm::cli {

namespace {

struct SynthArguments {
  std::string folder;
  std::string clip = enumDefault(synth::clipNames(), synth::SynthOptions{}.clip);
  synth::SynthOptions options;
  bool force = false;
  bool capture = false;
  // The options --capture sets, each with how to take the preset's value when the option
  // was not given (a given option wins over the preset).
  std::vector<std::pair<const CLI::Option*,
                        std::function<void(synth::SynthOptions&, const synth::SynthOptions&)>>>
      preset;
};

void run(const SynthArguments& args) {
  synth::SynthOptions options = args.options;
  if (args.capture) {
    const synth::SynthOptions capture = synth::withCapture(options);
    for (const auto& [option, take] : args.preset)
      if (option->count() == 0) take(options, capture);
  }
  options.clip = enumOption("synth", "--clip", synth::clipNames(), args.clip);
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
                "%d centers%s, seed %llu, %.1f s\n",
                args.folder.c_str(), args.clip.c_str(), options.frames, options.fps,
                static_cast<long long>(lo), static_cast<long long>(hi), sample.spacing,
                options.centers, options.ball ? ", a ball" : "",
                static_cast<unsigned long long>(options.seed), seconds);
  std::cout << line;
}

// The scan defects and the ball, each a flag of its own and all of them set by --capture.
// Remembers that `option` sets `field` of the scan defects, for --capture.
template <typename T>
CLI::Option* presettable(SynthArguments& args, CLI::Option* option, T synth::ScanDefects::*field) {
  args.preset.emplace_back(option,
                           [field](synth::SynthOptions& to, const synth::SynthOptions& from) {
                             to.defects.*field = from.defects.*field;
                           });
  return option;
}

template <typename T>
void defectOption(CLI::App& command, SynthArguments& args, const char* name,
                  T synth::ScanDefects::*field, const char* help) {
  presettable(args, command.add_option(name, args.options.defects.*field, help), field)
      ->capture_default_str();
}

void addDefectOptions(CLI::App& command, SynthArguments& args) {
  using D = synth::ScanDefects;
  command.add_flag("--capture", args.capture,
                   "Look like a real scanner's capture: every defect below and the ball, in "
                   "realistic amounts (options given as well override them)");
  presettable(args,
              command.add_flag("--open-floor,!--closed-floor", args.options.defects.openFloor,
                               "Cut the soles open where the feet touch the floor"),
              &D::openFloor);
  defectOption(command, args, "--floor-height", &D::floorHeight,
               "Height below which --open-floor cuts (units)");
  defectOption(command, args, "--head-cap", &D::headCap,
               "Depth of the cap cut off the top of the head (units; 0: none)");
  defectOption(command, args, "--occlusion", &D::occlusion,
               "Cut surface another part faces closer than this (units; 0: none): armpits, "
               "between the legs, the ball at the hand");
  defectOption(command, args, "--holes", &D::holes, "Small holes punched into every frame");
  defectOption(command, args, "--noise", &D::noise,
               "Standard deviation of noise along the normals (units; 1.75 tall)");
  defectOption(command, args, "--debris", &D::debris,
               "Tiny floating blobs per frame, closed and open");
  defectOption(command, args, "--non-manifold", &D::nonManifoldEdges,
               "Non-manifold edges per frame (flaps on the surface)");
  defectOption(command, args, "--degenerate", &D::degenerateTriangles,
               "Zero-area triangles per frame");
  const CLI::Option* ball = command.add_flag(
      "--ball,!--no-ball", args.options.ball,
      "A ball the right hand (the left in wave) holds, drops and catches after a bounce "
      "(ground_truth/prop.json)");
  args.preset.emplace_back(
      ball, [](synth::SynthOptions& to, const synth::SynthOptions& from) { to.ball = from.ball; });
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
  command->add_option("--clip", args->clip, "Motion: " + synth::clipNames().expected())
      ->capture_default_str();
  command->add_option("--frames", o.frames, "Number of frames")->capture_default_str();
  command->add_option("--fps", o.fps, "Frame rate written to settings.xml")->capture_default_str();
  command->add_option("--vertices", o.vertices, "Approximate vertices per frame")
      ->capture_default_str();
  command->add_option("--centers", o.centers, "Tracked centers per frame (0: none)")
      ->capture_default_str();
  command->add_option("--seed", o.seed, "Seed for centers and defects")->capture_default_str();
  addDefectOptions(*command, *args);
  command->add_flag("--force", args->force, "Replace the output folder if it exists");
  command->callback([args] { run(*args); });
}

}  // namespace tvm::cli
