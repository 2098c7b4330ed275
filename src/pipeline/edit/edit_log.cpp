#include "pipeline/edit/edit_log.h"

#include <fstream>
#include <sstream>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/json_integer.h"
#include "pipeline/formats/out_of_memory.h"
#include "pipeline/model/error.h"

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
  throw Error("unknown operation type '" + type + "'");
}

json brushToJson(const Brush& b) {
  json a = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      a.push_back(b.anisotropy(r, c));
  return {{"falloff", toString(b.falloff.shape)},
          {"radius", b.falloff.radius},
          {"anisotropy", a},
          {"strength", b.strength},
          {"paint", b.paint},
          {"locked", b.locked},
          {"affinityAware", b.affinityAware},
          {"negligible", b.negligible}};
}

Brush brushFromJson(const json& j) {
  Brush b;
  b.falloff.shape = falloffShapeFromString(j.at("falloff").get<std::string>());
  b.falloff.radius = j.at("radius").get<double>();
  const json& a = j.at("anisotropy");
  if (!a.is_array() || a.size() != 9) throw Error("brush anisotropy must have 9 numbers");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      b.anisotropy(r, c) = a[3 * r + c].get<float>();
  b.strength = j.at("strength").get<float>();
  b.paint = j.value("paint", std::vector<float>());
  b.locked = j.contains("locked") ? jsonIntegers<int32_t>(j.at("locked"), "brush.locked")
                                  : std::vector<int32_t>();
  b.affinityAware = j.value("affinityAware", false);
  b.negligible = j.value("negligible", 1e-6f);
  return b;
}

}  // namespace

json toJson(const Stroke& s) {
  return {{"frame", s.frame},
          {"operation", std::visit(OperationToJson{}, s.operation)},
          {"brush", brushToJson(s.brush)},
          {"carry",
           {{"method", s.carry.method == CarryMethod::Published ? "published" : "rigid"},
            {"neighbors", s.carry.neighbors},
            {"window", toString(s.carry.window.shape)},
            {"halfWidth", s.carry.window.halfWidth}}}};
}

Stroke strokeFromJson(const json& j) {
  try {
    Stroke s;
    s.frame = jsonInteger<int>(j.at("frame"), "frame");
    s.operation = operationFromJson(j.at("operation"));
    s.brush = brushFromJson(j.at("brush"));
    const json& c = j.at("carry");
    const std::string method = c.at("method").get<std::string>();
    if (method != "published" && method != "rigid")
      throw Error("unknown carry method '" + method + "'");
    s.carry.method = method == "rigid" ? CarryMethod::Rigid : CarryMethod::Published;
    s.carry.neighbors = jsonInteger<int>(c.at("neighbors"), "carry.neighbors");
    s.carry.window.shape = windowShapeFromString(c.at("window").get<std::string>());
    s.carry.window.halfWidth = c.at("halfWidth").get<double>();
    return s;
  } catch (const json::exception& e) {
    throw Error(std::string("malformed stroke: ") + e.what());
  }
}

json toJson(const SessionSettings& s) {
  return {{"binding",
           {{"weights", toString(s.binding.weights)},
            {"neighbors", s.binding.neighbors},
            {"softminShape", s.binding.softminShape},
            {"autoReach", s.binding.autoReach},
            {"autoMaximum", s.binding.autoMaximum}}},
          {"blending", toString(s.blending)},
          {"affinity",
           {{"distanceScale", s.affinity.distanceScale}, {"motionScale", s.affinity.motionScale}}}};
}

SessionSettings settingsFromJson(const json& j) {
  try {
    SessionSettings s;
    const json& b = j.at("binding");
    s.binding.weights = bindingWeightsFromString(b.at("weights").get<std::string>());
    s.binding.neighbors = jsonInteger<int>(b.at("neighbors"), "binding.neighbors");
    s.binding.softminShape = b.at("softminShape").get<float>();
    s.binding.autoReach = b.at("autoReach").get<float>();
    s.binding.autoMaximum = jsonInteger<int>(b.at("autoMaximum"), "binding.autoMaximum");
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
  return {{"format", "tvm-edit-log"},
          {"version", 1},
          {"session", toJson(log.settings)},
          {"strokes", strokes}};
}

EditLog editLogFromJson(const json& j) {
  if (!j.is_object() || j.value("format", "") != "tvm-edit-log")
    throw Error("not a tvm edit log (expected \"format\": \"tvm-edit-log\")");
  if (jsonIntegerOr<int>(j, "version", 0) != 1) throw Error("unsupported edit log version");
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
  return log;
}

void writeEditLog(const std::filesystem::path& file, const SessionSettings& settings,
                  const std::vector<Stroke>& strokes) {
  // Atomic: a save interrupted here leaves no half-written log beside the saved frames.
  writeFileAtomically(file, toJson(EditLog{settings, strokes}).dump(2) + "\n");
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

void replay(EditSession& session, const EditLog& log, const Progress& progress) {
  const size_t n = log.strokes.size();
  for (size_t i = 0; i < n; ++i) {
    Progress sub;
    if (progress)
      sub = [&](double f, std::string_view stage) {
        return progress((static_cast<double>(i) + f) / static_cast<double>(n), stage);
      };
    session.commit(log.strokes[i], sub);
  }
}

}  // namespace tvm
