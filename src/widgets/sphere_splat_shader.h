#pragma once
// Fragment code for VTK's point-gaussian mapper: a disc shaded as if it were a sphere facing
// the viewer (the offset within the splat is the sphere's normal in x and y). The editing
// overlay's centers and the Inspect mode's metric-coloured centers are drawn alike.
namespace tvm {

inline constexpr const char* kSphereSplatShader =
    "//VTK::Color::Impl\n"
    "float r2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (r2 > 1.0) { discard; }\n"
    "float facing = sqrt(1.0 - r2);\n"
    "diffuseColor *= 0.35 + 0.65 * facing;\n"
    "ambientColor *= 0.35 + 0.65 * facing;\n";

}  // namespace tvm
