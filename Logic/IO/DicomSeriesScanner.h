#pragma once
/// Finds the image series in a DICOM file or folder from headers only (no pixel data).
/// Files are grouped by SeriesInstanceUID and split further where orientation, size, echo
/// or image type differ. Slices are sorted by position along the slice normal, never by
/// file name or InstanceNumber; spacing comes from the positions; gaps, uneven spacing and
/// duplicate positions are reported as warnings, never interpolated away.
#include "Core/Progress.h"
#include "IO/DicomSeries.h"
#include "IO/Segmentation.h"

#include <string>
#include <vector>

namespace tv {

struct DicomScanResult {
  std::vector<DicomSeries> series;
  std::vector<std::string> skipped; ///< "FILE: reason" for files that are not DICOM images
  std::vector<SegmentationObject> segmentations; ///< SEG and RTSTRUCT objects (see Segmentation.h)
};

/// Throws InputError when `path` does not exist, cannot be read, is an empty folder, or
/// holds neither a DICOM image nor a segmentation object; a single non-DICOM file is an error
/// naming that file, and so is a corrupt or truncated SEG/RTSTRUCT (inspectSegmentation).
DicomScanResult scanDicom(const std::string& path, ProgressReporter& progress = silentProgress());

/// Sorts slices along the normal and derives geometry and warnings (exposed for tests).
void finalizeSeriesGeometry(DicomSeries& series, const glm::dvec3& rowDirection,
                            const glm::dvec3& columnDirection, const glm::dvec2& pixelSpacing,
                            double fallbackSliceSpacing);

} // namespace tv
