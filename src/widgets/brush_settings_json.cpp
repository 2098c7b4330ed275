#include "widgets/brush_settings_json.h"

#include <QJsonArray>
#include <QJsonValue>
#include <cmath>
#include <optional>
#include <string>

#include "pipeline/edit/falloff.h"
#include "pipeline/edit/time_window.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

QString text(std::string_view name) {
  return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

[[noreturn]] void fail(const QString& key, const QString& expected, const QJsonValue& got) {
  QString seen;
  switch (got.type()) {
    case QJsonValue::String:
      seen = QLatin1Char('"') + got.toString() + QLatin1Char('"');
      break;
    case QJsonValue::Double:
      seen = QString::number(got.toDouble());
      break;
    case QJsonValue::Bool:
      seen = got.toBool() ? QStringLiteral("true") : QStringLiteral("false");
      break;
    case QJsonValue::Array:
      seen = QStringLiteral("an array");
      break;
    case QJsonValue::Object:
      seen = QStringLiteral("an object");
      break;
    default:
      seen = QStringLiteral("null");
  }
  throw Error((key + QStringLiteral(": expected ") + expected + QStringLiteral(", got ") + seen)
                  .toStdString());
}

// The object under `key`, or an empty one when the key is missing.
QJsonObject object(const QJsonObject& json, const QString& key, const QString& path) {
  const QJsonValue value = json.value(key);
  if (value.isUndefined()) return {};
  if (!value.isObject()) fail(path, QStringLiteral("an object"), value);
  return value.toObject();
}

double number(const QJsonObject& json, const QString& key, const QString& path, double base,
              double low, double high) {
  const QJsonValue value = json.value(key);
  if (value.isUndefined()) return base;
  const QString range = QStringLiteral("a number in [%1, %2]").arg(low).arg(high);
  if (!value.isDouble()) fail(path, range, value);
  const double x = value.toDouble();
  if (!std::isfinite(x) || x < low || x > high) fail(path, range, value);
  return x;
}

// A name of `names` (aliases included), or `base` when the key is missing.
template <typename E>
E choice(const QJsonObject& json, const QString& key, const QString& path,
         const EnumNames<E>& names, E base) {
  const QJsonValue value = json.value(key);
  if (value.isUndefined()) return base;
  if (value.isString())
    if (const std::optional<E> e = names.find(value.toString().toStdString())) return *e;
  fail(path, QStringLiteral("one of ") + text(names.expected()), value);
}

}  // namespace

QJsonObject brushSettingsToJson(const BrushSettings& s) {
  const QJsonObject falloff{{QStringLiteral("shape"), text(toString(s.brush.falloff.shape))},
                            {QStringLiteral("radius"), s.brush.falloff.radius}};
  const QJsonObject window{{QStringLiteral("shape"), text(toString(s.carry.window.shape))},
                           {QStringLiteral("halfWidth"), s.carry.window.halfWidth}};
  const QJsonObject carry{{QStringLiteral("method"), text(toString(s.carry.method))},
                          {QStringLiteral("neighbors"), s.carry.neighbors},
                          {QStringLiteral("window"), window}};
  const QJsonObject surface{{QStringLiteral("weights"), text(toString(s.surface.weights))},
                            {QStringLiteral("neighbors"), s.surface.neighbors}};
  return {{QStringLiteral("falloff"), falloff},
          {QStringLiteral("strength"), static_cast<double>(s.brush.strength)},
          {QStringLiteral("affinityAware"), s.brush.affinityAware},
          {QStringLiteral("carry"), carry},
          {QStringLiteral("surface"), surface}};
}

BrushSettings brushSettingsFromJson(const QJsonObject& json, const BrushSettings& base) {
  BrushSettings s = base;
  const QJsonObject falloff = object(json, QStringLiteral("falloff"), QStringLiteral("falloff"));
  s.brush.falloff.shape = choice(falloff, QStringLiteral("shape"), QStringLiteral("falloff.shape"),
                                 falloffShapeNames(), base.brush.falloff.shape);
  s.brush.falloff.radius =
      number(falloff, QStringLiteral("radius"), QStringLiteral("falloff.radius"),
             base.brush.falloff.radius, 1e-9, 1e9);
  s.brush.strength = static_cast<float>(number(
      json, QStringLiteral("strength"), QStringLiteral("strength"), base.brush.strength, 0, 1));
  const QJsonValue affinity = json.value(QStringLiteral("affinityAware"));
  if (!affinity.isUndefined()) {
    if (!affinity.isBool())
      fail(QStringLiteral("affinityAware"), QStringLiteral("true or false"), affinity);
    s.brush.affinityAware = affinity.toBool();
  }
  const QJsonObject carry = object(json, QStringLiteral("carry"), QStringLiteral("carry"));
  s.carry.method = choice(carry, QStringLiteral("method"), QStringLiteral("carry.method"),
                          carryMethodNames(), base.carry.method);
  const double neighbors = number(carry, QStringLiteral("neighbors"),
                                  QStringLiteral("carry.neighbors"), base.carry.neighbors, 3, 256);
  if (neighbors != std::floor(neighbors))
    fail(QStringLiteral("carry.neighbors"), QStringLiteral("a whole number in [3, 256]"),
         carry.value(QStringLiteral("neighbors")));
  s.carry.neighbors = static_cast<int>(neighbors);
  const QJsonObject window =
      object(carry, QStringLiteral("window"), QStringLiteral("carry.window"));
  s.carry.window.shape =
      choice(window, QStringLiteral("shape"), QStringLiteral("carry.window.shape"),
             windowShapeNames(), base.carry.window.shape);
  s.carry.window.halfWidth =
      number(window, QStringLiteral("halfWidth"), QStringLiteral("carry.window.halfWidth"),
             base.carry.window.halfWidth, 0, 1e5);
  // The surface binding; neighbours 0 means automatic.
  const QJsonObject surface = object(json, QStringLiteral("surface"), QStringLiteral("surface"));
  s.surface.weights = choice(surface, QStringLiteral("weights"), QStringLiteral("surface.weights"),
                             bindingWeightsNames(), base.surface.weights);
  const double surfaceNeighbors =
      number(surface, QStringLiteral("neighbors"), QStringLiteral("surface.neighbors"),
             base.surface.neighbors, 0, 64);
  if (surfaceNeighbors != std::floor(surfaceNeighbors))
    fail(QStringLiteral("surface.neighbors"),
         QStringLiteral("a whole number in [0, 64] (0: automatic)"),
         surface.value(QStringLiteral("neighbors")));
  s.surface.neighbors = static_cast<int>(surfaceNeighbors);
  return s;
}

bool samePresetSettings(const BrushSettings& a, const BrushSettings& b) {
  return brushSettingsToJson(a) == brushSettingsToJson(b);
}

}  // namespace tvm
