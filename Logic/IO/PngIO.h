#pragma once
/// 8-bit RGB PNG files through VTK's PNG reader and writer (atomically written).
#include <cstdint>
#include <string>
#include <vector>

namespace tv {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb; ///< row-major, top row first, 3 bytes per pixel
};

void writePng(const RgbImage& image, const std::string& path);
RgbImage readPng(const std::string& path);

} // namespace tv
