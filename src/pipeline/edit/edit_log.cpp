#include "pipeline/edit/edit_log.h"

#include <fstream>
#include <sstream>

#include "pipeline/edit/stroke_settings_json.h"
#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/json_integer.h"
#include "pipeline/formats/out_of_memory.h"
#include "pipeline/model/error.h"
#include "pipeline/model/progress.h"

namespace tvm {

using nlohmann::json;

namespace {

json vec(const Eigen::Vector3f& v) {
  return json::array({v.x(), v.y(), v.z()});
}

Eigen::Vector3f vec3(const json& j) {
  if (!j.is_array() || j.size() != 3) throw Error("expected a 3-vector [x, y, z]");
  return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

json quat(const Eigen::Quaternionf& q) {
  return json::array({q.x(), q.y(), q.z(), q.w()});
}

Eigen::Quaternionf quat4(const json& j) {
  if (!j.is_array() || j.size() != 4) throw Error("expected a quaternion [x, y, z, w]");
  return {j[3].get<float>(), j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

struct OperationToJson {
  json operator()(const TranslateCenter& op) const {
    return {{"type", "translate"}, {"center", op.center}, {"translation", vec(op.translation)}};
  }
  json operator()(const TranslateCenters& op) const {
    return {{"type", "translate-selection"},
            {"centers", op.centers},
            {"translation", vec(op.translation)}};
  }
  json operator()(const RotateAbout& op) const {
    json j = {{"type", "rotate"}, {"axis", vec(op.axis)}, {"angle", op.angle}};
    if (op.pivotCenter >= 0)
      j["pivotCenter"] = op.pivotCenter;
    else
      j["pivotPoint"] = vec(op.pivotPoint);
    return j;
  }
  json operator()(const ScaleAbout& op) const {
    return {{"type", "scale"}, {"center", op.center}, {"factor", op.factor}};
  }
  json operator()(const RigidPerCenter& op) const {
    json motions = json::array();
    for (const DualQuaternion& q : op.motions)
      motions.push_back({{"real", quat(q.real)}, {"dual", quat(q.dual)}});
    return {{"type", "rigid-per-center"}, {"centers", op.centers}, {"motions", motions}};
  }
  json operator()(const RigidEffector& op) const {
    return {{"type", "rigid-effector"},
            {"center", op.center},
            {"rotation", quat(op.rotation)},
            {"translation", vec(op.translation)}};
  }
  json operator()(const BoneRotate& op) const {
    return {{"type", "bone"},    {"from", vec(op.from)},  {"to", vec(op.to)},
            {"angle", op.angle}, {"centers", op.centers}, {"farCenter", op.farCenter}};
  }
};

Operation operationFromJson(const json& j) {
  const std::string type = j.at("type").get<std::string>();
  if (type == "translate")
    return TranslateCenter{jsonInteger<int32_t>(j.at("center"), "center"),
                           vec3(j.at("translation"))};
  if (type == "translate-selection")
    return TranslateCenters{jsonIntegers<int32_t>(j.at("centers"), "centers"),
                            vec3(j.at("translation"))};
  if (type == "rotate") {
    RotateAbout op;
    op.axis = vec3(j.at("axis"));
    op.angle = j.at("angle").get<float>();
    if (j.contains("pivotCenter"))
      op.pivotCenter = jsonInteger<int32_t>(j["pivotCenter"], "pivotCenter");
    else
      op.pivotPoint = vec3(j.at("pivotPoint"));
    return op;
  }
  if (type == "scale")
    return ScaleAbout{jsonInteger<int32_t>(j.at("center"), "center"), j.at("factor").get<float>()};
  if (type == "rigid-per-center") {
    RigidPerCenter op;
    op.centers = jsonIntegers<int32_t>(j.at("centers"), "centers");
    for (const json& m : j.at("motions")) {
      DualQuaternion q;
      q.real = quat4(m.at("real"));
      q.dual = quat4(m.at("dual"));
      op.motions.push_back(q);
    }
    return op;
  }
  if (type == "bone") {
    BoneRotate op;
    op.from = vec3(j.at("from"));
    op.to = vec3(j.at("to"));
    op.angle = j.at("angle").get<float>();
    op.centers = jsonIntegers<int32_t>(j.at("centers"), "centers");
    op.farCenter = jsonInteger<int32_t>(j.at("farCenter"), "farCenter");
    return op;
  }
  if (type == "rigid-effector")
    return RigidEffector{j.at("center").get<int32_t>(), quat4(j.at("rotation")),
                         vec3(j.at("translation"))};
  throw Error("unknown operation type '" + type + "'");
}

// Every key the writer writes must be there: a replay does exactly what was done.
SettingsReading logReading(std::string path) {
  SettingsReading how;
  how.path = std::move(path);
  return how;
}

}  // namespace

json toJson(const Stroke& s) {
  json j = {{"frame", s.frame},
            {"operation", std::visit(OperationToJson{}, s.operation)},
            {"brush", toJson(s.brush)},
            {"carry", toJson(s.carry)}};
  // Written only when there, so the logs of strokes without them keep their bytes.
  if (s.anchor) j["anchor"] = vec(*s.anchor);
  if (s.mirror) j["mirror"] = {{"normal", vec(s.mirror->normal)}, {"offset", s.mirror->offset}};
  return j;
}

Stroke strokeFromJson(const json& j) {
  try {
    Stroke s;
    s.frame = jsonInteger<int>(j.at("frame"), "frame");
    s.operation = operationFromJson(j.at("operation"));
    s.brush = brushFromJson(j.at("brush"), Brush{}, logReading("brush"));
    s.carry = carryFromJson(j.at("carry"), CarrySettings{}, logReading("carry"));
    if (j.contains("anchor")) s.anchor = vec3(j["anchor"]);
    if (j.contains("mirror")) {
      const json& m = j["mirror"];
      // As written: the normal is unit already, and renormalising could change its bits.
      s.mirror = MirrorPlane{vec3(m.at("normal")), m.at("offset").get<float>()};
      validMirrorPlane(s.mirror->normal, s.mirror->offset);
    }
    return s;
  } catch (const json::exception& e) {
    throw Error(std::string("malformed stroke: ") + e.what());
  }
}

json toJson(const SessionSettings& s) {
  return {{"binding", toJson(s.binding)},
          {"blending", toString(s.blending)},
          {"affinity",
           {{"distanceScale", s.affinity.distanceScale}, {"motionScale", s.affinity.motionScale}}}};
}

SessionSettings settingsFromJson(const json& j) {
  try {
    SessionSettings s;
    s.binding = bindingFromJson(j.at("binding"), BindingSettings{}, logReading("session.binding"));
    s.blending = blendingFromString(j.at("blending").get<std::string>());
    s.affinity.distanceScale = j.at("affinity").at("distanceScale").get<double>();
    s.affinity.motionScale = j.at("affinity").at("motionScale").get<double>();
    return s;
  } catch (const json::exception& e) {
    throw Error(std::string("malformed session settings: ") + e.what());
  }
}

json toJson(const EditLog& log) {
  json strokes = json::array();
  for (const Stroke& s : log.strokes)
    strokes.push_back(toJson(s));
  json j = {{"format", "tvm-edit-log"},
            {"version", kEditLogVersion},
            {"session", toJson(log.settings)},
            {"strokes", strokes}};
  if (!log.earlier.empty()) {
    json earlier = json::array();
    for (const EditLog& e : log.earlier)
      earlier.push_back(toJson(EditLog{e.settings, e.strokes, {}}));
    j["earlier"] = earlier;
  }
  return j;
}

EditLog editLogFromJson(const json& j) {
  if (!j.is_object() || j.value("format", "") != "tvm-edit-log")
    throw Error("not a tvm edit log (expected \"format\": \"tvm-edit-log\")");
  const json version = j.value("version", json());
  if (version != 1 && version != kEditLogVersion)
    throw Error("unsupported edit log version " + version.dump() + " (expected 1 or " +
                std::to_string(kEditLogVersion) + ")");
  EditLog log;
  log.settings = settingsFromJson(j.at("session"));
  int index = 0;
  for (const json& s : j.at("strokes")) {
    try {
      log.strokes.push_back(strokeFromJson(s));
    } catch (const Error& e) {
      throw Error("stroke " + std::to_string(index) + ": " + e.what());
    }
    ++index;
  }
  if (const auto earlier = j.find("earlier"); earlier != j.end()) {
    if (!earlier->is_array()) throw Error("\"earlier\" must be a list of edit logs");
    for (const json& e : *earlier) {
      EditLog older = editLogFromJson(e);
      older.earlier.clear();
      log.earlier.push_back(std::move(older));
    }
  }
  return log;
}

void writeEditLog(const std::filesystem::path& file, const EditLog& log) {
  // Atomic: a save interrupted here leaves no half-written log beside the saved frames.
  writeFileAtomically(file, toJson(log).dump(2) + "\n");
}

EditLog readEditLog(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error("cannot read the edit log '" + file.string() + "'");
  in.close();
  return guardMemory(file, [&] { return parseEditLog(readFileBytes(file), file.string()); });
}

EditLog parseEditLog(std::string_view text, const std::string& fileName) {
  try {
    return editLogFromJson(json::parse(text));
  } catch (const json::exception& e) {
    throw Error("edit log '" + fileName + "': " + e.what());
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    throw Error("edit log '" + fileName + "': " + e.what());
  }
}

}  // namespace tvm
