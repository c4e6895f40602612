#include "IO/SlicePlacement.h"

#include "Core/Error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tv {

glm::dvec3 sliceNormal(const DicomSeries& reference) { return glm::normalize(reference.geometry.direction[2]); }

int nearestSlice(const DicomSeries& reference, const glm::dvec3& point, double* distanceMm) {
  const glm::dvec3 normal = sliceNormal(reference);
  const double along = glm::dot(point, normal);
  int best = -1;
  double bestDistance = 0.0;
  // Slice positions, not origin + k * spacing: a series with a gap keeps its true planes.
  for (std::size_t k = 0; k < reference.slices.size(); ++k) {
    const double d = along - glm::dot(reference.slices[k].position, normal);
    if (best < 0 || std::abs(d) < std::abs(bestDistance)) {
      best = int(k);
      bestDistance = d;
    }
  }
  if (distanceMm) *distanceMm = bestDistance;
  const double halfSpacing = 0.5 * reference.geometry.spacing.z;
  // A hair of tolerance so that a plane exactly between two slices is not refused by rounding.
  if (best < 0 || std::abs(bestDistance) > halfSpacing * (1.0 + 1e-6)) return -1;
  return best;
}

void checkBelongsTo(const SegmentationObject& object, const DicomSeries& reference) {
  if (!object.referencedSeriesUids.empty()) {
    const auto& uids = object.referencedSeriesUids;
    if (std::find(uids.begin(), uids.end(), reference.seriesInstanceUid) == uids.end())
      throw InputError(object.path, "references series " + object.referencedSeriesUid + ", not the given series " +
                                        reference.seriesInstanceUid);
    return;
  }
  if (!object.frameOfReferenceUid.empty() && !reference.frameOfReferenceUid.empty() &&
      object.frameOfReferenceUid != reference.frameOfReferenceUid)
    throw InputError(object.path, "frame of reference " + object.frameOfReferenceUid +
                                      " differs from the given series' " + reference.frameOfReferenceUid);
}

const SegmentDescription& findSegment(const SegmentationObject& object, int segmentNumber) {
  for (const auto& s : object.segments)
    if (s.number == segmentNumber) return s;
  throw InputError(object.path, "has no segment " + std::to_string(segmentNumber) + " (segments: " + listSegments(object) + ")");
}

std::string formatMillimetres(double value) {
  std::ostringstream s;
  s.precision(4);
  s << value << " mm";
  return s.str();
}

} // namespace tv
