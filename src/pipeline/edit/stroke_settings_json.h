#pragma once
// The JSON form of a stroke's settings: the brush, the carry and the surface binding, one
// object per struct, nested as the structs are:
//
//   brush:   {"falloff": {"shape": "gaussian", "radius": 0.12}, "anisotropy": [9 numbers],
//             "strength": 1, "paint": […], "locked": […], "affinityAware": false,
//             "negligible": 1e-6, "noFold": true}          (noFold only when on)
//   carry:   {"method": "chained-kabsch", "neighbors": 8,
//             "window": {"shape": "linear", "halfWidth": 10},
//             "amount": {"keys": [{"frame": 30, "value": 0, "ease": "smooth"}, …]}}
//                                                         (amount only when animated)
//   binding: {"weights": "linear-distance", "neighbors": 8, "softminShape": 2,
//             "autoReach": 0.75, "autoMaximum": 32}
//
// Edit logs (edit_log.h) write them whole; brush presets (the workstation's) write a part and
// read it over the current settings. Numbers read back to the same float bits. Names are read
// through the enums' tables, so older names ("published") still read.
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/edit/brush.h"
#include "pipeline/edit/operation.h"
#include "pipeline/edit/surface_binding.h"

namespace tvm {

nlohmann::json toJson(const Falloff& falloff);
nlohmann::json toJson(const Brush& brush);
nlohmann::json toJson(const TimeWindow& window);
nlohmann::json toJson(const CarrySettings& carry);
nlohmann::json toJson(const AmountCurve& amount);
nlohmann::json toJson(const BindingSettings& binding);

// A closed range of accepted numbers.
struct NumberRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
};

// How a reader treats what it finds.
struct SettingsReading {
  // A key that is not there: an error (an edit log replays exactly what was done), or the
  // base's value (a preset sets only what it names). Keys added after the first edit logs
  // (paint, locked, affinityAware, negligible) may always be left out.
  bool keysRequired = true;
  // The numbers accepted; counts must also be whole. The defaults take any number (the
  // session checks what it needs when it commits); a GUI narrows them to what its controls
  // can show.
  NumberRange radius, strength, carryNeighbors, halfWidth, surfaceNeighbors;
  // Where the object is in its file, for messages ("stroke 2: brush.falloff.shape: …").
  std::string path;
};

// Each reads `json` over `base` and throws Error naming the key by its path and what was
// expected, e.g. "falloff.shape: expected one of gaussian, wendland, hard or constant, got
// \"fuzzy\"". They also read version 1 edit logs' flat forms ("falloff": "gaussian" beside
// "radius"; "window": "all" beside "halfWidth").
Brush brushFromJson(const nlohmann::json& json, const Brush& base, const SettingsReading& how);
CarrySettings carryFromJson(const nlohmann::json& json, const CarrySettings& base,
                            const SettingsReading& how);
BindingSettings bindingFromJson(const nlohmann::json& json, const BindingSettings& base,
                                const SettingsReading& how);

}  // namespace tvm
