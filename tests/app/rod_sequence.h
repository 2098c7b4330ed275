#pragma once
// A tiny watertight sequence for CLI tests that must not depend on ../shared/data: a square
// rod 1 × 0.1 × 0.1 along x, sliding 0.05 along x per frame, written by hand in the published
// layout (meshes/rod_<f>.obj) with, optionally, three centers per frame on its axis.
#include <filesystem>
#include <fstream>
#include <string>

namespace tvm::test {

inline void writeRodSequence(const std::filesystem::path& folder, int frames, bool centers) {
  std::filesystem::create_directories(folder / "meshes");
  if (centers) std::filesystem::create_directories(folder / "centers");
  for (int f = 0; f < frames; ++f) {
    const double x0 = 0.05 * f;
    std::ofstream obj(folder / "meshes" / ("rod_" + std::to_string(f) + ".obj"));
    for (int v = 0; v < 8; ++v) {
      // Corners 1 … 8 of the unit cube in the usual order (bottom ring z = 0, then top).
      const int x = (v == 1 || v == 2 || v == 5 || v == 6),
                y = (v == 2 || v == 3 || v == 6 || v == 7);
      const int z = v >= 4;
      obj << "v " << x0 + x << " " << 0.1 * y - 0.05 << " " << 0.1 * z - 0.05 << "\n";
    }
    obj << "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
           "f 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";
    if (!centers) continue;
    std::ofstream xyz(folder / "centers" / ("rod_" + std::to_string(f) + ".xyz"));
    for (int c = 0; c < 3; ++c)
      xyz << x0 + (c + 0.5) / 3.0 << " 0 0\n";
  }
}

}  // namespace tvm::test
