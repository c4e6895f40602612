#include "IO/VolumeSource.h"

#include "Core/Error.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomVolumeReader.h"
#include "IO/NiftiIO.h"

#include <algorithm>
#include <filesystem>

namespace tv {

VolumeListing describeVolumes(const std::string& path, ProgressReporter& progress) {
  VolumeListing listing;
  std::error_code ec;
  if (isNiftiPath(path) && std::filesystem::is_regular_file(path, ec)) {
    VolumeDescription d;
    d.uid = std::filesystem::path(path).filename().string();
    d.description = "NIfTI";
    d.source = path;
    d.geometry = readNiftiGeometry(path, &d.pixelType);
    listing.volumes.push_back(std::move(d));
    return listing;
  }
  DicomScanResult scan = scanDicom(path, progress);
  listing.skipped = std::move(scan.skipped);
  listing.segmentations = std::move(scan.segmentations);
  for (DicomSeries& s : scan.series) {
    VolumeDescription d;
    d.uid = s.uid;
    d.modality = s.modality;
    d.description = s.description;
    d.pixelType = s.pixelType();
    d.source = std::filesystem::path(s.slices.front().path).parent_path().string();
    d.geometry = s.geometry;
    d.warnings = s.warnings;
    if (s.pet) d.suv = computeSuvBodyWeight(*s.pet);
    d.dicom = std::move(s);
    listing.volumes.push_back(std::move(d));
  }
  return listing;
}

namespace {

/// The volume with `uid` (empty: the only one).
const VolumeDescription& chooseVolume(const VolumeListing& listing, const std::string& uid) {
  const VolumeDescription* chosen = nullptr;
  if (listing.volumes.empty() && !listing.segmentations.empty())
    throw InputError(listing.segmentations.front().path,
                     "is a " + listing.segmentations.front().kind + " object, not an image series (see tumorvis seg import)");
  if (uid.empty()) {
    if (listing.volumes.size() != 1) {
      std::string uids;
      for (const auto& v : listing.volumes) uids += (uids.empty() ? "" : ", ") + v.uid;
      throw InputError(listing.volumes.empty() ? "" : listing.volumes.front().source,
                       std::to_string(listing.volumes.size()) + " series found; choose one with --series (" + uids + ")");
    }
    chosen = &listing.volumes.front();
  } else {
    for (const auto& v : listing.volumes)
      if (v.uid == uid) chosen = &v;
    if (!chosen) throw InputError(uid, "no series with this UID");
  }
  return *chosen;
}

} // namespace

ImageF loadVolume(const VolumeListing& listing, const std::string& uid, ProgressReporter& progress) {
  const VolumeDescription& chosen = chooseVolume(listing, uid);
  if (chosen.dicom) return readDicomVolume(*chosen.dicom, progress);
  return readNiftiFloat(chosen.source);
}

std::optional<ImageS16> loadVolumeInt16(const VolumeListing& listing, const std::string& uid, ProgressReporter& progress) {
  const VolumeDescription& chosen = chooseVolume(listing, uid);
  if (!chosen.dicom) return std::nullopt;
  return readDicomVolumeInt16(*chosen.dicom, progress);
}

std::optional<VoxelBuffer<std::int16_t>> loadVoxelsInt16(const VolumeListing& listing, const std::string& uid, ProgressReporter& progress) {
  const VolumeDescription& chosen = chooseVolume(listing, uid);
  if (!chosen.dicom) return std::nullopt;
  return readDicomVoxelsInt16(*chosen.dicom, progress);
}

ValueRange valueRange(const ImageF& image) {
  if (image.voxels.empty()) return {};
  const auto [lo, hi] = std::minmax_element(image.voxels.begin(), image.voxels.end());
  return {*lo, *hi};
}

} // namespace tv
