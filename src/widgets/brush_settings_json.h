#pragma once
// Brush settings as a JSON object, for named presets: what the brush dock edits (falloff
// shape and radius, strength, affinity, carry method and neighbours, time window). Painted
// weights and locks belong to a sequence and are not part of a preset.
//
//   {"falloff": {"shape": "gaussian", "radius": 0.12}, "strength": 1, "affinityAware": false,
//    "carry": {"method": "chained-kabsch", "neighbors": 8,
//              "window": {"shape": "linear", "halfWidth": 10}}}
//
// Reading applies the object over a base: a key left out keeps the base's value, so a
// shipped preset can leave the radius (in scene units, which depend on the sequence) alone.
#include <QJsonObject>
#include <QString>

#include "widgets/brush_panel.h"

namespace tvm {

QJsonObject brushSettingsToJson(const BrushSettings& settings);

// Throws Error naming the key and what was expected ("falloff.shape: expected one of …").
BrushSettings brushSettingsFromJson(const QJsonObject& json, const BrushSettings& base);

// Equal as far as a preset can tell (the keys above).
bool samePresetSettings(const BrushSettings& a, const BrushSettings& b);

}  // namespace tvm
