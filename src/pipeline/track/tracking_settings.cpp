#include "pipeline/track/tracking_settings.h"

#include <limits>

#include "pipeline/formats/json_integer.h"

namespace tvm {

const EnumNames<AffinityFilter>& affinityFilterNames() {
  static constexpr EnumName<AffinityFilter> kNames[] = {{AffinityFilter::Iir, "iir"},
                                                        {AffinityFilter::Min, "min"}};
  static constexpr EnumNames<AffinityFilter> kTable{"affinity filter", kNames, {}};
  return kTable;
}

std::string_view toString(AffinityFilter filter) {
  return affinityFilterNames().name(filter);
}

AffinityFilter affinityFilterFromString(std::string_view name) {
  return affinityFilterNames().parse(name);
}

nlohmann::json toJson(const RefinementOptions& o) {
  return {{"drop_below", o.dropBelow},
          {"max_drop_fraction", o.maxDropFraction},
          {"sweeps", o.sweeps},
          {"tolerance", o.tolerance}};
}

nlohmann::json toJson(const TrackingSettings& s) {
  nlohmann::json json = {
      {"voxelization",
       {{"grid", s.voxelizer.resolution},
        {"sequence_voxel_size", s.voxelizer.sequenceVoxelSize},
        {"inside_test", toString(s.voxelizer.insideTest)},
        {"winding_beta", s.voxelizer.beta}}},
      {"sampling",
       {{"method", toString(s.sampling.method)},
        {"centers", s.sampling.centers},
        {"seed", s.sampling.seed},
        {"iterations", s.sampling.iterations},
        {"over_relaxation", s.sampling.overRelaxation},
        {"tolerance", s.sampling.tolerance}}},
      {"tracking",
       {{"beta", s.beta},
        {"rest_shape_weight", s.restShapeWeight},
        {"rest_shape_tolerance", s.restShapeTolerance},
        {"rest_shape_blend", s.restShapeBlend},
        {"over_relaxation", s.overRelaxation},
        {"anderson_depth", s.andersonDepth},
        {"debris_cells", s.debrisCells},
        {"rigid_extrapolation", s.rigidExtrapolation},
        {"max_iterations", s.maxIterations},
        {"max_iterations_first_step", s.maxIterationsFirstStep},
        {"convergence", s.convergence},
        {"mu", s.mu},
        {"proximity_falloff", s.proximityFalloff},
        {"motion_falloff", s.motionFalloff},
        {"alpha", s.alpha},
        {"filter", toString(s.filter)}}},
      {"refinement", s.refinement ? toJson(*s.refinement) : nlohmann::json(nullptr)},
  };
  // Only a segment of a longer sequence has it (tvm track --segments).
  if (s.voxelizer.sharedVoxelSize > 0)
    json["voxelization"]["shared_voxel_size"] = s.voxelizer.sharedVoxelSize;
  return json;
}

TrackingSettings trackingSettingsFromJson(const nlohmann::json& json) {
  TrackingSettings s;
  const auto& v = json.at("voxelization");
  s.voxelizer.resolution = jsonInteger<int>(v.at("grid"), "grid", 1, kMaxGrid);
  s.voxelizer.sequenceVoxelSize = v.at("sequence_voxel_size").get<bool>();
  s.voxelizer.insideTest = insideTestFromString(v.at("inside_test").get<std::string>());
  s.voxelizer.beta = v.at("winding_beta").get<double>();
  s.voxelizer.sharedVoxelSize = v.value("shared_voxel_size", 0.0);
  const auto& l = json.at("sampling");
  // Absent from reports written before the multilevel sampler: those runs sampled plainly.
  s.sampling.method = l.contains("method")
                          ? lloydMethodFromString(l.at("method").get<std::string>())
                          : LloydMethod::Plain;
  s.sampling.centers = jsonInteger<int>(l.at("centers"), "centers", 1, kMaxCenters);
  s.sampling.seed = jsonInteger<uint64_t>(l.at("seed"), "seed");
  s.sampling.iterations = jsonInteger<int>(l.at("iterations"), "iterations", 0, kMaxIterations);
  s.sampling.overRelaxation = l.at("over_relaxation").get<double>();
  s.sampling.tolerance = l.at("tolerance").get<double>();
  const auto& t = json.at("tracking");
  s.beta = t.at("beta").get<double>();
  // Absent from reports written before it existed (those runs had no elastic term).
  s.restShapeWeight = t.value("rest_shape_weight", 0.0);
  // Runs before the tolerance existed held the elastic term everywhere.
  s.restShapeTolerance = t.value("rest_shape_tolerance", std::numeric_limits<double>::infinity());
  s.restShapeBlend = t.value("rest_shape_blend", false);  // absent: added, as it was
  s.overRelaxation = t.at("over_relaxation").get<double>();
  // Absent from reports written before acceleration existed (plain iteration).
  s.andersonDepth = jsonIntegerOr<int>(t, "anderson_depth", 0, 0, 64);
  s.debrisCells = t.value("debris_cells", 0.0);  // absent: every voxel was tracked
  s.rigidExtrapolation = t.value("rigid_extrapolation", false);
  s.maxIterations = jsonInteger<int>(t.at("max_iterations"), "max_iterations", 0, kMaxIterations);
  // Absent from reports written before it existed (those runs used the same cap throughout).
  s.maxIterationsFirstStep =
      jsonIntegerOr<int>(t, "max_iterations_first_step", s.maxIterations, 0, kMaxIterations);
  s.convergence = t.at("convergence").get<double>();
  s.mu = t.at("mu").get<double>();
  s.proximityFalloff = t.at("proximity_falloff").get<double>();
  s.motionFalloff = t.at("motion_falloff").get<double>();
  s.alpha = t.at("alpha").get<double>();
  s.filter = affinityFilterFromString(t.at("filter").get<std::string>());
  if (json.contains("refinement") && !json.at("refinement").is_null()) {
    const auto& r = json.at("refinement");
    RefinementOptions o;
    o.dropBelow = r.at("drop_below").get<double>();
    o.maxDropFraction = r.at("max_drop_fraction").get<double>();
    o.sweeps = jsonInteger<int>(r.at("sweeps"), "sweeps", 0, kMaxIterations);
    o.tolerance = r.at("tolerance").get<double>();
    s.refinement = o;
  }
  return s;
}

}  // namespace tvm
