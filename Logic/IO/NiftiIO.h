#pragma once
/// NIfTI read and write through ITK. ITK converts NIfTI's RAS to LPS on read and back on
/// write, so every image in Tumorvis is LPS; this file is the only RAS boundary.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/VoxelBuffer.h"

#include <string>

namespace tv {

bool isNiftiPath(const std::string& path);

/// Header only: geometry and the stored component type ("uint8", "float", ...).
Geometry readNiftiGeometry(const std::string& path, std::string* pixelType = nullptr);
ImageF readNiftiFloat(const std::string& path);
/// Mask voxels as stored (cast to uint8); use for label and mask images.
ImageU8 readNiftiMask(const std::string& path);
/// Voxels that must be whole numbers in 0..maxLabel (a tumor index: 0..63); the first other
/// voxel is an InputError naming its index, its value and `meaning` (what the file should be).
ImageU8 readNiftiLabels(const std::string& path, int maxLabel, const std::string& meaning);

struct NiftiWriteOptions {
  /// Store as int16 when every voxel is an integer in its range (lossless, half the size,
  /// the stored type of most MR and CT series); otherwise float.
  bool compactIntegers = false;
};

/// Writes atomically: a partial file is never left at `path`. A cancel requested through
/// `progress` while writing leaves no file (tv::Cancelled before the rename).
void writeNifti(const ImageF& image, const std::string& path, const NiftiWriteOptions& options = {},
                ProgressReporter& progress = silentProgress());
void writeNifti(const ImageU8& image, const std::string& path, ProgressReporter& progress = silentProgress());
/// int16 as stored: the same file writeNifti(ImageF, compactIntegers) writes for these values.
void writeNifti(const ImageS16& image, const std::string& path, ProgressReporter& progress = silentProgress());
/// The same file for the same voxels in a VoxelBuffer (`convert`).
void writeNifti(const VoxelBuffer<std::int16_t>& voxels, const std::string& path, ProgressReporter& progress = silentProgress());

} // namespace tv
