#include "IO/RtStructReader.h"

#include "Core/Error.h"
#include "IO/DicomCodecs.h"
#include "IO/SlicePlacement.h"

#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmrt/drtstrct.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace tv {

namespace {

std::string text(OFString value) { return std::string(value.c_str()); }

void readStructureSet(DcmItem& dataset, DRTStructureSetIOD& structureSet, const std::string& path) {
  const OFCondition status = structureSet.read(dataset);
  if (status.bad()) throw InputError(path, "not a readable RT Structure Set (" + std::string(status.text()) + ")");
}

/// Toggles (XOR) the pixels of one slice whose centres lie inside the polygon (u, v in pixel
/// units of that slice). XOR of every contour of a ROI on a slice is the even-odd rule across
/// contours, so a contour inside another cuts a hole.
void togglePolygon(const std::vector<glm::dvec2>& polygon, std::size_t nx, std::size_t ny, std::vector<std::uint8_t>& parity) {
  std::vector<double> crossings;
  for (std::size_t j = 0; j < ny; ++j) {
    const double y = double(j);
    crossings.clear();
    for (std::size_t e = 0; e < polygon.size(); ++e) {
      const glm::dvec2 a = polygon[e], b = polygon[(e + 1) % polygon.size()];
      // Half-open in y so that a vertex on the scanline is counted once.
      if ((a.y <= y) == (b.y <= y)) continue;
      crossings.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t c = 0; c + 1 < crossings.size(); c += 2) {
      // Clamped to the row in floating point first: a contour far off the grid gives crossings
      // (1e115 mm) that no integer holds.
      const long first = long(std::clamp(std::ceil(crossings[c]), 0.0, double(nx)));
      const long last = long(std::clamp(std::ceil(crossings[c + 1]) - 1.0, -1.0, double(nx) - 1.0));
      for (long i = first; i <= last; ++i) parity[j * nx + std::size_t(i)] ^= 1;
    }
  }
}

} // namespace

void inspectRtStruct(DcmItem& dataset, SegmentationObject& object) {
  DRTStructureSetIOD structureSet;
  readStructureSet(dataset, structureSet, object.path);
  OFString value;
  auto& frames = structureSet.getReferencedFrameOfReferenceSequence();
  for (std::size_t f = 0; f < frames.getNumberOfItems(); ++f) {
    auto& frame = frames.getItem(f);
    if (object.frameOfReferenceUid.empty() && frame.getFrameOfReferenceUID(value).good())
      object.frameOfReferenceUid = text(value);
    auto& studies = frame.getRTReferencedStudySequence();
    for (std::size_t s = 0; s < studies.getNumberOfItems(); ++s) {
      auto& series = studies.getItem(s).getRTReferencedSeriesSequence();
      for (std::size_t r = 0; r < series.getNumberOfItems(); ++r)
        if (series.getItem(r).getSeriesInstanceUID(value).good() && !value.empty())
          object.referencedSeriesUids.push_back(text(value));
    }
  }
  std::map<Sint32, std::string> interpreted;
  auto& observations = structureSet.getRTROIObservationsSequence();
  for (std::size_t o = 0; o < observations.getNumberOfItems(); ++o) {
    Sint32 roi = 0;
    if (observations.getItem(o).getReferencedROINumber(roi).good() &&
        observations.getItem(o).getRTROIInterpretedType(value).good())
      interpreted[roi] = text(value);
  }
  std::map<Sint32, std::size_t> closedContours;
  auto& roiContours = structureSet.getROIContourSequence();
  for (std::size_t c = 0; c < roiContours.getNumberOfItems(); ++c) {
    Sint32 roi = 0;
    if (roiContours.getItem(c).getReferencedROINumber(roi).bad()) continue;
    auto& contours = roiContours.getItem(c).getContourSequence();
    for (std::size_t k = 0; k < contours.getNumberOfItems(); ++k) {
      if (contours.getItem(k).getContourGeometricType(value).good() && value == "CLOSED_PLANAR") closedContours[roi]++;
      auto& images = contours.getItem(k).getContourImageSequence();
      for (std::size_t i = 0; i < images.getNumberOfItems(); ++i)
        if (images.getItem(i).getReferencedSOPInstanceUID(value).good() && !value.empty() &&
            std::find(object.referencedInstanceUids.begin(), object.referencedInstanceUids.end(), text(value)) ==
                object.referencedInstanceUids.end())
          object.referencedInstanceUids.push_back(text(value));
    }
  }
  auto& rois = structureSet.getStructureSetROISequence();
  for (std::size_t r = 0; r < rois.getNumberOfItems(); ++r) {
    SegmentDescription d;
    Sint32 number = 0;
    if (rois.getItem(r).getROINumber(number).bad()) throw InputError(object.path, "ROI without ROINumber (corrupt)");
    d.number = int(number);
    if (rois.getItem(r).getROIName(value).good()) d.label = text(value);
    d.algorithmType = interpreted[number];
    d.frameCount = closedContours[number];
    object.segments.push_back(d);
  }
  if (object.segments.empty()) throw InputError(object.path, "RT Structure Set without StructureSetROISequence (corrupt)");
}

ImageU8 readRtStructMask(const SegmentationObject& object, int roiNumber, const DicomSeries& reference,
                         std::vector<std::string>& warnings) {
  registerDicomCodecs();
  checkBelongsTo(object, reference);
  const SegmentDescription& described = findSegment(object, roiNumber);
  const std::string roiName = "ROI " + std::to_string(roiNumber) + " (" + described.label + ")";
  DcmFileFormat file;
  const OFCondition status = file.loadFile(object.path.c_str());
  if (status.bad()) throw InputError(object.path, "RTSTRUCT is corrupt or truncated (" + std::string(status.text()) + ")");
  DRTStructureSetIOD structureSet;
  readStructureSet(*file.getDataset(), structureSet, object.path);

  const Geometry& g = reference.geometry;
  const std::size_t nx = g.size[0], ny = g.size[1];
  std::map<int, std::vector<std::uint8_t>> parityBySlice;
  std::size_t contoursUsed = 0;
  double worstPlaneDistance = 0.0;
  auto& roiContours = structureSet.getROIContourSequence();
  for (std::size_t c = 0; c < roiContours.getNumberOfItems(); ++c) {
    Sint32 roi = 0;
    if (roiContours.getItem(c).getReferencedROINumber(roi).bad() || roi != roiNumber) continue;
    auto& contours = roiContours.getItem(c).getContourSequence();
    for (std::size_t n = 0; n < contours.getNumberOfItems(); ++n) {
      auto& contour = contours.getItem(n);
      OFString type;
      contour.getContourGeometricType(type);
      const std::string contourName = "contour " + std::to_string(n + 1) + " of " + roiName;
      if (type != "CLOSED_PLANAR") {
        warnings.push_back(object.path + ": " + contourName + " is " + text(type) + ", not CLOSED_PLANAR; ignored");
        continue;
      }
      OFVector<Float64> data;
      if (contour.getContourData(data).bad() || data.size() % 3 != 0 || data.size() < 9)
        throw InputError(object.path, contourName + " has no valid ContourData (x,y,z triplets, at least 3 points)");
      int slice = -1;
      std::vector<glm::dvec2> polygon;
      for (std::size_t p = 0; p < data.size(); p += 3) {
        const glm::dvec3 point(data[p], data[p + 1], data[p + 2]);
        if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
          throw InputError(object.path, contourName + ": ContourData point " + std::to_string(p / 3 + 1) + " is not a finite number");
        double distance = 0;
        const int k = nearestSlice(reference, point, &distance);
        if (k < 0)
          throw InputError(object.path, contourName + ": point (" + std::to_string(point.x) + ", " + std::to_string(point.y) +
                                            ", " + std::to_string(point.z) + ") lies off every slice plane (" +
                                            formatMillimetres(std::abs(distance)) + " from the nearest)");
        if (slice >= 0 && k != slice)
          throw InputError(object.path, contourName + " is not in one slice plane (points on slices " +
                                            std::to_string(slice + 1) + " and " + std::to_string(k + 1) + ")");
        slice = k;
        worstPlaneDistance = std::max(worstPlaneDistance, std::abs(distance));
        const glm::dvec3 d = point - reference.slices[std::size_t(k)].position;
        polygon.push_back({glm::dot(d, g.direction[0]) / g.spacing.x, glm::dot(d, g.direction[1]) / g.spacing.y});
      }
      auto& parity = parityBySlice[slice];
      if (parity.empty()) parity.assign(nx * ny, 0);
      togglePolygon(polygon, nx, ny, parity);
      ++contoursUsed;
    }
  }
  if (worstPlaneDistance > 0.01 * g.spacing.z)
    warnings.push_back(object.path + ": contour points of " + roiName + " lie up to " +
                       formatMillimetres(worstPlaneDistance) + " from the slice planes; each contour was placed on the nearest slice");
  if (contoursUsed == 0) throw InputError(object.path, roiName + " is empty (no CLOSED_PLANAR contour)");
  ImageU8 mask(g, 0);
  std::size_t count = 0;
  for (const auto& [k, parity] : parityBySlice)
    for (std::size_t p = 0; p < nx * ny; ++p)
      if (parity[p]) {
        mask.voxels[std::size_t(k) * nx * ny + p] = 1;
        ++count;
      }
  if (count == 0) throw InputError(object.path, roiName + " is empty (its contours enclose no voxel centre of the grid)");
  return mask;
}

} // namespace tv
