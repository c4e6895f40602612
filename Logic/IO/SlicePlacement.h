#pragma once
/// Where a plane or a point given in LPS lies on a scanned series' slices: the one rule by
/// which both SEG frames and RTSTRUCT contours are placed (nearest slice plane, within half a
/// slice spacing), and the checks that a segmentation object belongs to the given series.
#include "IO/DicomSeries.h"
#include "IO/Segmentation.h"

#include <string>

namespace tv {

/// Index of the reference slice whose plane is nearest to `point` along the series normal, or
/// -1 when it is more than half a slice spacing from every slice. `distanceMm` receives the
/// distance to the nearest slice plane (signed: along the normal).
int nearestSlice(const DicomSeries& reference, const glm::dvec3& point, double* distanceMm = nullptr);

/// The slice normal of the reference (unit, LPS).
glm::dvec3 sliceNormal(const DicomSeries& reference);

/// InputError naming object.path when the object references series other than `reference`
/// (by SeriesInstanceUID) or, when it names no series, another FrameOfReferenceUID.
void checkBelongsTo(const SegmentationObject& object, const DicomSeries& reference);

/// The segment's description, or InputError listing the segments.
const SegmentDescription& findSegment(const SegmentationObject& object, int segmentNumber);

/// "X mm" with 4 significant digits, for messages.
std::string formatMillimetres(double value);

} // namespace tv
