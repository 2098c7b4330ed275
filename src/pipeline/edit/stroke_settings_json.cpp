#include "pipeline/edit/stroke_settings_json.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "pipeline/formats/json_integer.h"
#include "pipeline/model/error.h"

namespace tvm {

using nlohmann::json;

namespace {

std::string text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string seen(const json& got) {
  if (got.is_array()) return "an array";
  if (got.is_object()) return "an object";
  return got.dump();
}

// Reads the keys of one object, naming each by its path in messages. An object that is not
// there (a preset without "carry") reads as all its keys missing.
class Reader {
 public:
  Reader(const json* object, std::string path, const SettingsReading& how)
      : object_(object), path_(std::move(path)), how_(how) {
    if (object_ && !object_->is_object()) fail("", "an object", object_);
  }

  // The object under `key`; a version 1 log's flat form is read by the caller.
  Reader object(const std::string& key, bool required) const {
    return Reader(find(key, required), where(key), how_);
  }
  const json* find(const std::string& key, bool required) const {
    const json* value = nullptr;
    if (object_) {
      const auto it = object_->find(key);
      if (it != object_->end()) value = &*it;
    }
    if (!value && required && how_.keysRequired) fail(key, {}, nullptr);
    return value;
  }

  double real(const std::string& key, double base, NumberRange range, bool required) const {
    return number(key, base, range, required, false);
  }
  int count(const std::string& key, int base, NumberRange range, bool required) const {
    return static_cast<int>(number(key, base, range, required, true));
  }
  bool flag(const std::string& key, bool base, bool required) const {
    const json* value = find(key, required);
    if (!value) return base;
    if (!value->is_boolean()) fail(key, "true or false", value);
    return value->get<bool>();
  }
  template <typename E>
  E name(const std::string& key, E base, const EnumNames<E>& names, bool required) const {
    const json* value = find(key, required);
    if (!value) return base;
    if (value->is_string())
      if (const std::optional<E> e = names.find(value->get<std::string>())) return *e;
    fail(key, "one of " + names.expected(), value);
  }
  template <typename T>
  std::vector<T> list(const std::string& key, const std::vector<T>& base) const {
    const json* value = find(key, false);
    if (!value) return base;
    if (!value->is_array()) fail(key, "an array of numbers", value);
    std::vector<T> out;
    out.reserve(value->size());
    for (const json& x : *value) {
      if (!x.is_number()) fail(key, "an array of numbers", value);
      if constexpr (std::is_integral_v<T>)
        out.push_back(jsonInteger<T>(x, key));  // get<int>() of 1e30 is undefined behaviour
      else
        out.push_back(x.get<T>());
    }
    return out;
  }

  // A finite number in `range`; `whole`: also an int.
  double number(const std::string& key, double base, NumberRange range, bool required,
                bool whole) const {
    const json* value = find(key, required);
    if (!value) return base;
    const std::string expected = (whole ? "a whole number" : "a number") + rangeText(range);
    if (!value->is_number()) fail(key, expected, value);
    const double x = value->get<double>();
    const bool ok = std::isfinite(x) && x >= range.low && x <= range.high &&
                    (!whole || (x == std::floor(x) && std::abs(x) <= INT32_MAX));
    if (!ok) fail(key, expected, value);
    return x;
  }

  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const json* got) const {
    const std::string at = key.empty() ? path_ : where(key);
    throw Error((at.empty() ? "" : at + ": ") +
                (got ? "expected " + expected + ", got " + seen(*got) : std::string("missing")));
  }
  const SettingsReading& how() const { return how_; }

 private:
  std::string where(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  static std::string rangeText(NumberRange r) {
    if (std::isinf(r.low) && std::isinf(r.high)) return "";
    if (std::isinf(r.high)) return " ≥ " + text(r.low);
    if (std::isinf(r.low)) return " ≤ " + text(r.high);
    return " in [" + text(r.low) + ", " + text(r.high) + "]";
  }

  const json* object_;
  std::string path_;
  const SettingsReading& how_;
};

// A falloff or a time window: {"shape": name, <number>: x} under `key`, or version 1 logs'
// flat form, the name under `key` and the number beside it ("falloff": "gaussian",
// "radius": r).
template <typename E>
std::pair<E, double> shapeAndNumber(const Reader& in, const std::string& key,
                                    const EnumNames<E>& names, E baseShape,
                                    const std::string& number, double baseNumber,
                                    NumberRange range) {
  const json* value = in.find(key, true);
  if (value && value->is_string())
    return {in.name(key, baseShape, names, true), in.real(number, baseNumber, range, true)};
  const Reader object = in.object(key, true);
  return {object.name("shape", baseShape, names, true),
          object.real(number, baseNumber, range, true)};
}

// {"keys": [{"frame": 30, "value": 0, "ease": "smooth"}, …]}
AmountCurve amountFromJson(const Reader& in) {
  const json* keys = in.find("keys", true);
  if (!keys) return {};
  if (!keys->is_array()) in.fail("keys", "an array of keys", keys);
  AmountCurve curve;
  for (size_t i = 0; i < keys->size(); ++i) {
    const Reader key(&(*keys)[i], "keys[" + std::to_string(i) + "]", in.how());
    AmountKey k;
    k.frame = key.count("frame", 0, {}, true);
    k.value = static_cast<float>(key.real("value", 1, {0.0, 1e30}, true));
    k.ease = key.name("ease", AmountEase::Smooth, amountEaseNames(), true);
    curve.keys.push_back(k);
  }
  try {
    validateAmount(curve);
  } catch (const Error& e) {
    in.fail("keys", std::string("keys with ascending frames (") + e.what() + ")", keys);
  }
  return curve;
}

}  // namespace

json toJson(const Falloff& f) {
  return {{"shape", toString(f.shape)}, {"radius", f.radius}};
}

json toJson(const Brush& b) {
  json a = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      a.push_back(b.anisotropy(r, c));
  json j = {{"falloff", toJson(b.falloff)}, {"anisotropy", a},
            {"strength", b.strength},       {"paint", b.paint},
            {"locked", b.locked},           {"affinityAware", b.affinityAware},
            {"negligible", b.negligible}};
  if (b.noFold) j["noFold"] = true;  // only when on: strokes from before keep their bytes
  return j;
}

json toJson(const AmountCurve& curve) {
  json keys = json::array();
  for (const AmountKey& k : curve.keys)
    keys.push_back({{"frame", k.frame}, {"value", k.value}, {"ease", toString(k.ease)}});
  return {{"keys", keys}};
}

json toJson(const TimeWindow& w) {
  return {{"shape", toString(w.shape)}, {"halfWidth", w.halfWidth}};
}

json toJson(const CarrySettings& c) {
  json j = {
      {"method", toString(c.method)}, {"neighbors", c.neighbors}, {"window", toJson(c.window)}};
  if (c.amount.animated()) j["amount"] = toJson(c.amount);  // only when animated, as noFold
  return j;
}

json toJson(const BindingSettings& b) {
  return {{"weights", toString(b.weights)},
          {"neighbors", b.neighbors},
          {"softminShape", b.softminShape},
          {"autoReach", b.autoReach},
          {"autoMaximum", b.autoMaximum}};
}

Brush brushFromJson(const json& j, const Brush& base, const SettingsReading& how) {
  const Reader in(&j, how.path, how);
  Brush b = base;
  std::tie(b.falloff.shape, b.falloff.radius) =
      shapeAndNumber(in, "falloff", falloffShapeNames(), base.falloff.shape, "radius",
                     base.falloff.radius, how.radius);
  if (const json* a = in.find("anisotropy", true)) {
    if (!a->is_array() || a->size() != 9) in.fail("anisotropy", "9 numbers (a 3 × 3 matrix)", a);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const json& x = (*a)[3 * r + c];
        if (!x.is_number()) in.fail("anisotropy", "9 numbers (a 3 × 3 matrix)", a);
        b.anisotropy(r, c) = x.get<float>();
      }
  }
  b.strength = static_cast<float>(in.real("strength", base.strength, how.strength, true));
  b.paint = in.list<float>("paint", base.paint);
  b.locked = in.list<int32_t>("locked", base.locked);
  b.affinityAware = in.flag("affinityAware", base.affinityAware, false);
  b.negligible = static_cast<float>(in.real("negligible", base.negligible, {}, false));
  b.noFold = in.flag("noFold", base.noFold, false);
  return b;
}

CarrySettings carryFromJson(const json& j, const CarrySettings& base, const SettingsReading& how) {
  const Reader in(&j, how.path, how);
  CarrySettings c = base;
  c.method = in.name("method", base.method, carryMethodNames(), true);
  c.neighbors = in.count("neighbors", base.neighbors, how.carryNeighbors, true);
  std::tie(c.window.shape, c.window.halfWidth) =
      shapeAndNumber(in, "window", windowShapeNames(), base.window.shape, "halfWidth",
                     base.window.halfWidth, how.halfWidth);
  if (in.find("amount", false)) c.amount = amountFromJson(in.object("amount", false));
  return c;
}

BindingSettings bindingFromJson(const json& j, const BindingSettings& base,
                                const SettingsReading& how) {
  const Reader in(&j, how.path, how);
  BindingSettings b = base;
  b.weights = in.name("weights", base.weights, bindingWeightsNames(), true);
  b.neighbors = in.count("neighbors", base.neighbors, how.surfaceNeighbors, true);
  b.softminShape = static_cast<float>(in.real("softminShape", base.softminShape, {}, true));
  b.autoReach = static_cast<float>(in.real("autoReach", base.autoReach, {}, true));
  b.autoMaximum = in.count("autoMaximum", base.autoMaximum, {}, true);
  return b;
}

}  // namespace tvm
