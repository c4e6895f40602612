#pragma once
/// 8-bit RGB PNG files through ITK's PNGImageIO (atomically written).
#include "Core/Progress.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tv {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb; ///< row-major, top row first, 3 bytes per pixel
};

/// With `cancel`, a cancel requested while the file was written discards it (tv::Cancelled,
/// nothing left at `path`); see PendingFile::commit.
void writePng(const RgbImage& image, const std::string& path, const ProgressReporter* cancel = nullptr);
RgbImage readPng(const std::string& path);

} // namespace tv
