#pragma once
/// One entry point for "a path the user gave": a NIfTI file, a DICOM file, or a folder of
/// DICOM files. describeVolumes() reads headers only; loadVolume() reads one volume.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/DicomSeries.h"
#include "IO/PetSuv.h"
#include "IO/Segmentation.h"
#include "IO/VoxelBuffer.h"

#include <optional>
#include <string>
#include <vector>

namespace tv {

struct VolumeDescription {
  std::string uid;          ///< series UID (DICOM) or the file name (NIfTI)
  std::string modality;
  std::string description;
  std::string pixelType;
  std::string source;       ///< the file or folder it came from
  Geometry geometry;
  std::vector<std::string> warnings;
  std::optional<SuvConversion> suv; ///< PT series
  std::optional<DicomSeries> dicom; ///< present for DICOM series
};

struct VolumeListing {
  std::vector<VolumeDescription> volumes;
  std::vector<std::string> skipped; ///< files in a folder that were not DICOM images
  std::vector<SegmentationObject> segmentations; ///< SEG and RTSTRUCT objects found
};

VolumeListing describeVolumes(const std::string& path, ProgressReporter& progress = silentProgress());

/// Loads the volume with `uid` (empty: the only one; an error if there are several).
ImageF loadVolume(const VolumeListing& listing, const std::string& uid, ProgressReporter& progress = silentProgress());
/// The volume loadVolume would load, as int16 when it is a DICOM series whose values are all
/// whole numbers in int16's range (readDicomVolumeInt16); nullopt otherwise (NIfTI, other
/// values): then loadVolume. The same errors as loadVolume.
std::optional<ImageS16> loadVolumeInt16(const VolumeListing& listing, const std::string& uid, ProgressReporter& progress = silentProgress());
/// The same voxels in a VoxelBuffer (readDicomVoxelsInt16): what `convert` writes.
std::optional<VoxelBuffer<std::int16_t>> loadVoxelsInt16(const VolumeListing& listing, const std::string& uid,
                                                         ProgressReporter& progress = silentProgress());

struct ValueRange {
  float min = 0, max = 0;
};
ValueRange valueRange(const ImageF& image);

} // namespace tv
