#pragma once
/// Reads the pixels of a scanned DICOM series into a float volume in LPS geometry:
/// per-slice rescale slope/intercept applied, 8/16/32-bit signed and unsigned, any byte
/// order, multi-frame, and the compressed transfer syntaxes DCMTK decodes (JPEG, JPEG-LS,
/// RLE); other codecs give a clear "codec unavailable" error. The size is checked against
/// the caps and the available memory before anything is allocated.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/DicomSeries.h"
#include "IO/VoxelBuffer.h"

#include <cstdint>
#include <optional>

namespace tv {

ImageF readDicomVolume(const DicomSeries& series, ProgressReporter& progress = silentProgress());
/// The same voxels as int16 when every one of readDicomVolume's values is a whole number in
/// int16's range (the stored type of most MR and CT series): no float volume, half the memory.
/// nullopt when a value is not (then read the float volume); the same errors otherwise.
std::optional<ImageS16> readDicomVolumeInt16(const DicomSeries& series, ProgressReporter& progress = silentProgress());
/// readDicomVolumeInt16's voxels in a VoxelBuffer (no zero fill before the parallel reading):
/// what `convert` writes.
std::optional<VoxelBuffer<std::int16_t>> readDicomVoxelsInt16(const DicomSeries& series, ProgressReporter& progress = silentProgress());

} // namespace tv
