// `tvm edit <seq> [--log edits.json] [operations…] [--out folder]`: apply or replay edits
// headless, through the same EditSession the GUI drives, and save the result (with its
// edit log) as a new folder.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/enum_option.h"
#include "app/cli/progress_bar.h"
#include "app/cli/stale_temporaries_report.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/edit/edit_log.h"
#include "pipeline/edit/mirror_plane.h"
#include "pipeline/edit/reference_edit_file.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/model/error.h"

namespace tvm::cli {
namespace {

struct EditArguments {
  std::string sequence;
  std::string out;
  std::string log;
  std::vector<double> translate;  // CENTER FRAME X Y Z
  std::vector<double> rotate;     // CENTER FRAME AXIS_X AXIS_Y AXIS_Z DEGREES
  std::vector<double> scale;      // CENTER FRAME FACTOR
  std::vector<double> rigid;      // CENTER FRAME X Y Z AXIS_X AXIS_Y AXIS_Z DEGREES
  std::vector<std::string> dqEdit;
  int dqFrame = 0;
  std::vector<double> grab;  // FRAME PX PY PZ X Y Z
  std::vector<double> bone;  // FRAME AX AY AZ BX BY BZ DEGREES
  std::vector<int32_t> boneCenters;
  int boneFar = -1;
  std::vector<std::string> amount;  // FRAME:VALUE[:EASE]
  bool mirror = false;
  std::vector<double> mirrorPlane;  // NX NY NZ OFFSET
  bool noFold = false;
  // Brush
  std::string falloff = enumDefault(falloffShapeNames(), Brush{}.falloff.shape);
  std::optional<double> radius, sigma;
  float strength = 1.0f;
  bool affinityAware = false;
  std::vector<int32_t> locked;
  // Carry
  std::string carry = enumDefault(carryMethodNames(), CarrySettings{}.method);
  int kabschNeighbors = CarrySettings{}.neighbors;
  std::string window = enumDefault(windowShapeNames(), TimeWindow{}.shape);
  double windowHalfWidth = 0;
  // Session (ignored with --log, which records its own)
  std::string surfaceWeights = enumDefault(bindingWeightsNames(), BindingSettings{}.weights);
  int surfaceNeighbors = BindingSettings{}.neighbors;
  std::string blending = enumDefault(blendingNames(), SessionSettings{}.blending);
  bool quiet = false;
};

Brush brushOf(const EditArguments& a, double spacing) {
  Brush b;
  b.falloff.shape = enumOption("edit", "--falloff", falloffShapeNames(), a.falloff);
  if (a.radius && a.sigma) throw Error("edit: give --radius or --sigma, not both");
  if (a.sigma) {
    if (!(*a.sigma > 0)) throw Error("edit: --sigma must be positive");
    b.falloff = Falloff::gaussianSigma(*a.sigma);
  } else {
    b.falloff.radius = a.radius.value_or(defaultBrushRadius(spacing));
  }
  b.strength = a.strength;
  b.affinityAware = a.affinityAware;
  b.locked = a.locked;
  b.noFold = a.noFold;
  return b;
}

// "30:0", "60:1:hold": a key of the amount curve.
AmountKey amountKeyOf(const std::string& text) {
  const size_t first = text.find(':');
  const size_t second = first == std::string::npos ? first : text.find(':', first + 1);
  try {
    if (first == std::string::npos) throw std::invalid_argument(text);
    AmountKey k;
    size_t used = 0;
    const std::string frame = text.substr(0, first);
    k.frame = std::stoi(frame, &used);
    if (used != frame.size()) throw std::invalid_argument(text);
    const std::string value = text.substr(first + 1, second - first - 1);
    k.value = std::stof(value, &used);
    if (used != value.size()) throw std::invalid_argument(text);
    if (second != std::string::npos)
      k.ease = enumOption("edit", "--amount EASE", amountEaseNames(), text.substr(second + 1));
    return k;
  } catch (const std::logic_error&) {
    throw Error("edit: --amount key '" + text + "' is not FRAME:VALUE or FRAME:VALUE:EASE");
  }
}

AmountCurve amountOf(const EditArguments& a) {
  AmountCurve curve;
  for (const std::string& key : a.amount)
    curve.keys.push_back(amountKeyOf(key));
  try {
    validateAmount(curve);
  } catch (const Error& e) {
    throw Error(std::string("edit: --amount: ") + e.what());
  }
  return curve;
}

CarrySettings carryOf(const EditArguments& a) {
  CarrySettings c;
  c.method = enumOption("edit", "--carry", carryMethodNames(), a.carry);
  c.neighbors = a.kabschNeighbors;
  c.window.shape = enumOption("edit", "--window", windowShapeNames(), a.window);
  c.window.halfWidth = a.windowHalfWidth;
  c.amount = amountOf(a);
  return c;
}

int integer(double v, const char* what) {
  if (v != std::floor(v)) throw Error(std::string("edit: ") + what + " must be an integer");
  return static_cast<int>(v);
}

Eigen::Vector3f vec3(const std::vector<double>& v, size_t at) {
  return Eigen::Vector3d(v[at], v[at + 1], v[at + 2]).cast<float>();
}

std::optional<MirrorPlane> mirrorOf(const EditArguments& a, const EditSession& session) {
  if (a.mirror && !a.mirrorPlane.empty())
    throw Error("edit: give --mirror or --mirror-plane, not both");
  if (!a.mirrorPlane.empty())
    return validMirrorPlane(vec3(a.mirrorPlane, 0), static_cast<float>(a.mirrorPlane[3]));
  if (a.mirror) return findMirrorPlane(session.centers(0));
  return std::nullopt;
}

// The surface-anchored and bone strokes, through the document as the workstation makes them.
void addArtistStrokes(const EditArguments& a, const EditDocument& document, const Brush& brush,
                      const CarrySettings& carry, std::vector<Stroke>& strokes) {
  if (!a.grab.empty()) {
    const int frame = integer(a.grab[0], "--grab FRAME");
    strokes.push_back(document.anchoredStroke(frame, vec3(a.grab, 1),
                                              TranslateCenter{0, vec3(a.grab, 4)}, brush, carry));
  }
  if (!a.bone.empty()) {
    BoneRotate op;
    op.from = vec3(a.bone, 1);
    op.to = vec3(a.bone, 4);
    op.angle = static_cast<float>(a.bone[7] * 3.14159265358979323846 / 180.0);
    op.centers = a.boneCenters;
    op.farCenter = a.boneFar;
    if (op.centers.empty() && op.farCenter < 0)
      throw Error("edit: --bone needs --bone-centers or --bone-far (the centers it moves)");
    strokes.push_back(document.strokeOf(integer(a.bone[0], "--bone FRAME"), op, brush, carry));
  }
}

std::vector<Stroke> strokesOf(const EditArguments& a, int centers, double spacing,
                              const std::optional<MirrorPlane>& mirror) {
  std::vector<Stroke> strokes;
  Stroke base;
  base.brush = brushOf(a, spacing);
  base.carry = carryOf(a);
  base.mirror = mirror;
  if (!a.translate.empty()) {
    Stroke s = base;
    s.frame = integer(a.translate[1], "--translate FRAME");
    s.operation = TranslateCenter{
        integer(a.translate[0], "--translate CENTER"),
        Eigen::Vector3d(a.translate[2], a.translate[3], a.translate[4]).cast<float>()};
    strokes.push_back(s);
  }
  if (!a.rotate.empty()) {
    Stroke s = base;
    s.frame = integer(a.rotate[1], "--rotate FRAME");
    RotateAbout op;
    op.pivotCenter = integer(a.rotate[0], "--rotate CENTER");
    op.axis = Eigen::Vector3d(a.rotate[2], a.rotate[3], a.rotate[4]).cast<float>();
    op.angle = static_cast<float>(a.rotate[5] * 3.14159265358979323846 / 180.0);
    s.operation = op;
    strokes.push_back(s);
  }
  if (!a.scale.empty()) {
    Stroke s = base;
    s.frame = integer(a.scale[1], "--scale FRAME");
    s.operation = ScaleAbout{integer(a.scale[0], "--scale CENTER"), static_cast<float>(a.scale[2])};
    strokes.push_back(s);
  }
  if (!a.rigid.empty()) {
    Stroke s = base;
    s.frame = integer(a.rigid[1], "--rigid FRAME");
    RigidEffector op;
    op.center = integer(a.rigid[0], "--rigid CENTER");
    op.translation = Eigen::Vector3d(a.rigid[2], a.rigid[3], a.rigid[4]).cast<float>();
    const Eigen::Vector3d axis(a.rigid[5], a.rigid[6], a.rigid[7]);
    if (!(axis.norm() > 0)) throw Error("edit: --rigid needs a non-zero axis");
    op.rotation = Eigen::Quaternionf(
        Eigen::AngleAxisf(static_cast<float>(a.rigid[8] * 3.14159265358979323846 / 180.0),
                          axis.normalized().cast<float>()));
    s.operation = op;
    strokes.push_back(s);
  }
  if (!a.dqEdit.empty()) {
    Stroke s = base;
    s.frame = a.dqFrame;
    s.operation = readReferenceEdit(a.dqEdit[0], a.dqEdit[1], centers);
    strokes.push_back(s);
  }
  return strokes;
}

void run(const EditArguments& a) {
  const std::filesystem::path input = a.sequence;
  std::optional<EditLog> log;
  if (!a.log.empty()) log = readEditLog(a.log);
  SessionSettings settings;
  if (log) {
    settings = log->settings;
  } else {
    settings.binding.weights =
        enumOption("edit", "--surface-weights", bindingWeightsNames(), a.surfaceWeights);
    settings.binding.neighbors = a.surfaceNeighbors;
    settings.blending = enumOption("edit", "--blending", blendingNames(), a.blending);
  }
  // A misspelt option fails before the sequence loads (minutes on a large one), not after.
  brushOf(a, 1.0);
  carryOf(a);
  const std::filesystem::path target =
      a.out.empty() ? defaultSaveFolder(input, std::chrono::system_clock::now())
                    : std::filesystem::path(a.out);
  if (std::filesystem::exists(target))
    throw Error("edit: output folder '" + target.string() + "' already exists");
  removeStaleTemporariesBeside(target);

  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar("edit", a.quiet);
  const Progress progress = bar.callback();
  auto stage = [&](double from, double to) -> Progress {
    return [=](double f, std::string_view s) { return progress(from + (to - from) * f, s); };
  };
  Sequence sequence = loadSequence(input, stage(0.0, 0.3));
  EditDocument document(std::make_unique<EditSession>(std::move(sequence), settings), input);
  const EditSession& session = document.session();
  std::vector<Stroke> strokes = log ? log->strokes : std::vector<Stroke>();
  const bool anyOperation = !a.translate.empty() || !a.rotate.empty() || !a.scale.empty() ||
                            !a.rigid.empty() || !a.dqEdit.empty() || !a.grab.empty() ||
                            !a.bone.empty();
  // The spacing is only computed when a default radius needs it (it visits every frame).
  const double spacing =
      anyOperation && !a.radius && !a.sigma ? session.trajectoryAffinity().spacing() : 1.0;
  document.setMirror(mirrorOf(a, session));
  for (Stroke& s : strokesOf(a, session.centerCount(), spacing, document.mirror()))
    strokes.push_back(std::move(s));
  addArtistStrokes(a, document, brushOf(a, spacing), carryOf(a), strokes);
  if (strokes.empty())
    throw Error(
        "edit: nothing to do (give --log, --translate, --rotate, --scale, --rigid, --dq-edit, "
        "--grab or --bone)");
  // No bindAll: each commit binds only the surface blocks its moved centers reach.
  document.replay(EditLog{settings, strokes, {}}, stage(0.3, 0.8));
  const std::filesystem::path written = document.save(target, stage(0.8, 1.0));
  bar.finish();
  for (const std::string& warning : document.lastSaveWarnings())
    std::cerr << "warning: " << warning << "\n";
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << written.string() << ": " << strokes.size() << " edit"
            << (strokes.size() == 1 ? "" : "s") << " applied to " << session.frameCount()
            << " frames, " << seconds << " s\n";
}

}  // namespace

void addEditCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "edit",
      "Apply edits to a tracked sequence headless (from an edit log and/or single operations) "
      "and save the result with its edit log as a new folder");
  auto a = std::make_shared<EditArguments>();
  command->add_option("sequence", a->sequence, "Sequence folder (with centers)")->required();
  command->add_option("--out", a->out, "Output folder (default: <seq>_<timestamp> beside it)");
  command->add_option("--log", a->log, "Replay this edit log (edits.json) first");
  command->add_option("--translate", a->translate, "Move center CENTER of frame FRAME by X Y Z")
      ->expected(5)
      ->type_name("CENTER FRAME X Y Z");
  command
      ->add_option("--rotate", a->rotate,
                   "Turn about center CENTER of frame FRAME, axis AX AY AZ, by DEGREES")
      ->expected(6)
      ->type_name("CENTER FRAME AX AY AZ DEGREES");
  command->add_option("--scale", a->scale, "Grow or shrink about CENTER in FRAME by FACTOR")
      ->expected(3)
      ->type_name("CENTER FRAME FACTOR");
  command
      ->add_option("--rigid", a->rigid,
                   "Move center CENTER of frame FRAME rigidly: turn by DEGREES about axis AX AY AZ "
                   "through the center, then translate by X Y Z (a VR grab)")
      ->expected(9)
      ->type_name("CENTER FRAME X Y Z AX AY AZ DEGREES");
  command
      ->add_option("--dq-edit", a->dqEdit,
                   "The reference editor's edit: indices.txt transformations.txt")
      ->expected(2)
      ->type_name("INDICES TRANSFORMATIONS");
  command->add_option("--dq-frame", a->dqFrame, "Frame the --dq-edit applies to")
      ->capture_default_str();
  command
      ->add_option("--grab", a->grab,
                   "Grab the surface at point PX PY PZ of frame FRAME and drag it by X Y Z: the "
                   "brush spreads from that point and the point follows the drag (no folds)")
      ->expected(7)
      ->type_name("FRAME PX PY PZ X Y Z");
  command
      ->add_option("--bone", a->bone,
                   "Bend the bone's centers (--bone-centers or --bone-far) in frame FRAME by "
                   "DEGREES about the axis through A and B, rigidly")
      ->expected(8)
      ->type_name("FRAME AX AY AZ BX BY BZ DEGREES");
  command->add_option("--bone-centers", a->boneCenters, "The centers --bone moves (a selection)");
  command->add_option("--bone-far", a->boneFar,
                      "Instead of --bone-centers: the bone's far-end center; each center turns as "
                      "rigidly as it moves with it over the sequence");
  command
      ->add_option("--amount", a->amount,
                   "Animate the edits: the amount at absolute frames, FRAME:VALUE[:EASE] keys "
                   "(EASE " +
                       amountEaseNames().expected() + ", towards the next key; smooth by default)")
      ->type_name("FRAME:VALUE[:EASE] ...");
  command->add_flag("--mirror", a->mirror,
                    "Mirror every edit across the plane frame 0's centers are symmetric about");
  command
      ->add_option("--mirror-plane", a->mirrorPlane,
                   "Mirror every edit across the plane NX x + NY y + NZ z = OFFSET")
      ->expected(4)
      ->type_name("NX NY NZ OFFSET");
  command->add_flag("--no-fold", a->noFold,
                    "Keep the surface from folding: a steep motion is applied as a flow of small "
                    "steps (always on for --grab)");
  command->add_option("--falloff", a->falloff, falloffShapeNames().expected())
      ->capture_default_str();
  std::ostringstream radiusFactor;
  radiusFactor << defaultBrushRadius(1.0);
  command->add_option("--radius", a->radius,
                      "Brush radius (Gaussian: weight 0.01 there; Wendland: support; hard: "
                      "threshold); default " +
                          radiusFactor.str() +
                          " × the sequence's mean center spacing (mean "
                          "distance of a center to its nearest other center, over all frames)");
  command->add_option("--sigma", a->sigma, "Gaussian σ instead of --radius: w = exp(−σ d²)");
  command->add_option("--strength", a->strength, "Brush strength")->capture_default_str();
  command->add_flag("--affinity-aware", a->affinityAware,
                    "Weight by how the centers move with the effector over the sequence");
  command->add_option("--lock", a->locked, "Centers that never move");
  command
      ->add_option("--carry", a->carry,
                   carryMethodNames().expected() +
                       " (chained-kabsch: the effector's nearest centers, Kabsch-fitted frame to "
                       "frame, the published editor's carry, also read as published; rigid: the "
                       "most affine centers, weighted Kabsch to each frame)")
      ->capture_default_str();
  command->add_option("--kabsch-neighbors", a->kabschNeighbors, "Neighbours of the carry")
      ->capture_default_str();
  command->add_option("--window", a->window, windowShapeNames().expected())->capture_default_str();
  command->add_option("--window-frames", a->windowHalfWidth, "Half width of the time window")
      ->capture_default_str();
  command
      ->add_option("--surface-weights", a->surfaceWeights,
                   bindingWeightsNames().expected() +
                       " (linear-distance: 1 − d_i/d_k, the published editor's, also read as "
                       "published)")
      ->capture_default_str();
  command->add_option("--surface-neighbors", a->surfaceNeighbors, "Surface neighbours, 0: auto")
      ->capture_default_str();
  command->add_option("--blending", a->blending, blendingNames().expected())->capture_default_str();
  command->add_flag("--quiet", a->quiet, "No progress bar");
  command->callback([a] { run(*a); });
}

}  // namespace tvm::cli
