#pragma once
/// NIfTI read and write through ITK. ITK converts NIfTI's RAS to LPS on read and back on
/// write, so every image in Tumorvis is LPS; this file is the only RAS boundary.
#include "Core/Image.h"

#include <string>

namespace tv {

bool isNiftiPath(const std::string& path);

/// Header only: geometry and the stored component type ("uint8", "float", ...).
Geometry readNiftiGeometry(const std::string& path, std::string* pixelType = nullptr);
ImageF readNiftiFloat(const std::string& path);
/// Mask voxels as stored (cast to uint8); use for label and mask images.
ImageU8 readNiftiMask(const std::string& path);

struct NiftiWriteOptions {
  /// Store as int16 when every voxel is an integer in its range (lossless, half the size,
  /// the stored type of most MR and CT series); otherwise float.
  bool compactIntegers = false;
};

/// Writes atomically: a partial file is never left at `path`.
void writeNifti(const ImageF& image, const std::string& path, const NiftiWriteOptions& options = {});
void writeNifti(const ImageU8& image, const std::string& path);

} // namespace tv
