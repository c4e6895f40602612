#pragma once
/// Shared by the SEG and RTSTRUCT fuzz targets and the seed generator: one small reference
/// image series (the grid the seeds' segments are placed on), and the run of one input
/// through inspectSegmentation and readSegmentationMask for every segment it lists.
#include "FuzzInput.h"

#include "Core/Error.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/Segmentation.h"

#include <filesystem>

namespace tv::fuzz {

/// 12 x 10 x 4 voxels, 1 x 1 x 2 mm, oblique neither: small frames keep the executions fast.
inline Geometry segmentationReferenceGeometry() {
  Geometry g;
  g.size = {12, 10, 4};
  g.spacing = glm::dvec3(1.0, 1.0, 2.0);
  g.origin = glm::dvec3(-6.0, -5.0, 0.0);
  return g;
}

/// Writes the reference series into `folder` (replacing it) and returns it as scanned.
inline DicomSeries writeSegmentationReference(const std::string& folder) {
  std::filesystem::remove_all(folder);
  ImageF image(segmentationReferenceGeometry(), 1.f);
  writeDicomSeries(image, folder, DicomWriteOptions{});
  return scanDicom(folder).series.at(0);
}

/// One input as a segmentation object of `kind` ("SEG" or "RTSTRUCT"; other files are
/// skipped). The reference takes the object's series and frame of reference UIDs, so that
/// the fuzzer reaches the placement and pixel code instead of stopping at "another series".
/// Bad input must end in InputError; anything else is a finding.
inline void runSegmentationInput(const std::uint8_t* data, std::size_t size, const char* kind) {
  static const DicomSeries reference =
      writeSegmentationReference(scratchFolder() + "/tv-fuzz-reference-" + std::to_string(getpid()));
  const std::string path = writeInput(data, size, ".dcm");
  try {
    const std::optional<SegmentationObject> object = inspectSegmentation(path);
    if (!object || object->kind != kind) return;
    DicomSeries matching = reference;
    if (!object->referencedSeriesUid.empty()) matching.seriesInstanceUid = object->referencedSeriesUid;
    if (!object->frameOfReferenceUid.empty()) matching.frameOfReferenceUid = object->frameOfReferenceUid;
    std::vector<std::string> warnings;
    std::size_t tried = 0;
    for (const SegmentDescription& segment : object->segments) {
      if (++tried > 4) break; // each segment reads the whole object again
      try {
        readSegmentationMask(*object, segment.number, matching, &warnings);
      } catch (const InputError&) {
      }
    }
  } catch (const InputError&) {
  }
}

} // namespace tv::fuzz
