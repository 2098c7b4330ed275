#pragma once
// An RGB image and its PNG bytes, for the report's thumbnails. The PNG's zlib stream uses
// stored (uncompressed) blocks: valid for every reader, no compression library needed, and a
// 320 × 320 thumbnail is 300 KB — the report stays one file a browser opens at once.
#include <cstdint>
#include <string>
#include <vector>

namespace tvm::qareport {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, top row first, 3 bytes per pixel

  RgbImage(int w, int h, uint8_t grey = 255)
      : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, grey) {}
  void set(int x, int y, uint8_t r, uint8_t g, uint8_t b) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    uint8_t* p = &rgb[(static_cast<size_t>(y) * width + x) * 3];
    p[0] = r, p[1] = g, p[2] = b;
  }
};

std::string encodePng(const RgbImage& image);

}  // namespace tvm::qareport
