#include "IO/DicomSegReader.h"

#include "Core/Error.h"
#include "IO/DicomCodecs.h"
#include "IO/SlicePlacement.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmfg/fginterface.h>
#include <dcmtk/dcmfg/fgpixmsr.h>
#include <dcmtk/dcmfg/fgplanor.h>
#include <dcmtk/dcmfg/fgplanpo.h>
#include <dcmtk/dcmfg/fgseg.h>
#include <dcmtk/dcmiod/iodutil.h>
#include <dcmtk/dcmseg/segdoc.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace tv {

namespace {

/// DcmSegmentation::loadDataset of DCMTK 3.6.7 loses the object it made when reading fails: it
/// deletes its out-parameter, still null there, instead of the object (about 10 KB per bad
/// file, and the fuzzer's memory grows without bound). This subclass reaches the protected
/// constructor and read(), so the caller owns the object on every path. The decompression is
/// the one loadDataset does first (RLE and the other encapsulated syntaxes through the codecs
/// registerDicomCodecs registered).
struct OwnedSegmentation : DcmSegmentation {
  static std::unique_ptr<DcmSegmentation> load(DcmDataset& dataset, OFCondition& status) {
    status = EC_Normal;
    if (!dataset.hasRepresentation(EXS_LittleEndianExplicit, nullptr) && dataset.getOriginalXfer() != EXS_Unknown &&
        DcmXfer(dataset.getOriginalXfer()).isEncapsulated())
      status = DcmIODUtil::decompress(dataset);
    if (status.bad()) return nullptr;
    std::unique_ptr<OwnedSegmentation> segmentation(new OwnedSegmentation());
    status = segmentation->read(dataset);
    return segmentation;
  }
};

/// Where one frame lies in LPS and what its pixels mean.
struct FramePlane {
  glm::dvec3 position{0.0}, row{1, 0, 0}, column{0, 1, 0};
  glm::dvec2 spacing{1.0}; // along a row (between columns), along a column (between rows)
};

std::string frameName(std::size_t frame) { return "frame " + std::to_string(frame + 1); }

FramePlane framePlane(FGInterface& groups, std::size_t frame, const std::string& path) {
  FramePlane plane;
  const Uint32 f = Uint32(frame);
  auto* position = static_cast<FGPlanePosPatient*>(groups.get(f, DcmFGTypes::EFG_PLANEPOSPATIENT));
  if (!position || position->getImagePositionPatient(plane.position.x, plane.position.y, plane.position.z).bad())
    throw InputError(path, frameName(frame) + " has no PlanePositionSequence (cannot be placed on the reference)");
  auto* orientation = static_cast<FGPlaneOrientationPatient*>(groups.get(f, DcmFGTypes::EFG_PLANEORIENTPATIENT));
  if (!orientation || orientation->getImageOrientationPatient(plane.row.x, plane.row.y, plane.row.z, plane.column.x,
                                                              plane.column.y, plane.column.z).bad())
    throw InputError(path, frameName(frame) + " has no PlaneOrientationSequence");
  if (glm::length(plane.row) < 1e-6 || glm::length(plane.column) < 1e-6)
    throw InputError(path, frameName(frame) + " has a zero ImageOrientationPatient vector");
  plane.row = glm::normalize(plane.row);
  plane.column = glm::normalize(plane.column);
  auto* measures = static_cast<FGPixelMeasures*>(groups.get(f, DcmFGTypes::EFG_PIXELMEASURES));
  Float64 betweenRows = 0, betweenColumns = 0;
  if (!measures || measures->getPixelSpacing(betweenRows, 0).bad() || measures->getPixelSpacing(betweenColumns, 1).bad() ||
      !(betweenRows > 0) || !(betweenColumns > 0))
    throw InputError(path, frameName(frame) + " has no valid PixelSpacing (PixelMeasuresSequence)");
  // PixelSpacing is (between rows, between columns); spacing.x is the step along a row.
  plane.spacing = glm::dvec2(betweenColumns, betweenRows);
  return plane;
}

bool sameInPlaneGrid(const FramePlane& plane, const glm::dvec3& slicePosition, const DicomSeries& reference, int rows,
                     int columns) {
  const Geometry& g = reference.geometry;
  const double tolerance = 0.01 * std::min(g.spacing.x, g.spacing.y);
  const glm::dvec3 normal = sliceNormal(reference);
  glm::dvec3 offset = plane.position - slicePosition;
  offset -= normal * glm::dot(offset, normal);
  return rows == int(g.size[1]) && columns == int(g.size[0]) && glm::dot(plane.row, g.direction[0]) > 1 - 1e-5 &&
         glm::dot(plane.column, g.direction[1]) > 1 - 1e-5 && std::abs(plane.spacing.x - g.spacing.x) < 1e-4 * g.spacing.x &&
         std::abs(plane.spacing.y - g.spacing.y) < 1e-4 * g.spacing.y && glm::length(offset) < tolerance;
}

struct SegmentFrame {
  FramePlane plane;
  double along = 0.0;               // plane position along the reference's slice normal
  std::vector<std::uint8_t> pixels; // 0/1, rows x columns
};

/// Set pixels of the frame, and how many of them have centres outside the reference grid in-plane.
std::pair<std::size_t, std::size_t> pixelsOutside(const SegmentFrame& frame, const glm::dvec3& slicePosition,
                                                  const Geometry& g, int rows, int columns) {
  std::size_t set = 0, outside = 0;
  for (int v = 0; v < rows; ++v)
    for (int u = 0; u < columns; ++u) {
      if (!frame.pixels[std::size_t(v) * std::size_t(columns) + std::size_t(u)]) continue;
      ++set;
      const glm::dvec3 p = frame.plane.position + frame.plane.row * (u * frame.plane.spacing.x) +
                           frame.plane.column * (v * frame.plane.spacing.y);
      const glm::dvec3 d = p - slicePosition;
      const double i = glm::dot(d, g.direction[0]) / g.spacing.x, j = glm::dot(d, g.direction[1]) / g.spacing.y;
      if (i < -0.5 || j < -0.5 || i >= double(g.size[0]) - 0.5 || j >= double(g.size[1]) - 0.5) ++outside;
    }
  return {set, outside};
}

/// The SEG's slice spacing: SpacingBetweenSlices (else SliceThickness) of its (first frame's)
/// pixel measures, else the smallest step between its frames' planes, else the reference's.
double segmentationSliceSpacing(FGInterface& groups, const std::vector<SegmentFrame>& frames, double referenceSpacing) {
  if (auto* measures = static_cast<FGPixelMeasures*>(groups.get(0, DcmFGTypes::EFG_PIXELMEASURES))) {
    Float64 value = 0;
    if (measures->getSpacingBetweenSlices(value).good() && value > 0) return value;
    if (measures->getSliceThickness(value).good() && value > 0) return value;
  }
  std::vector<double> planes;
  for (const auto& f : frames) planes.push_back(f.along);
  std::sort(planes.begin(), planes.end());
  double step = 0;
  for (std::size_t i = 1; i < planes.size(); ++i)
    if (planes[i] - planes[i - 1] > 1e-3 && (step == 0 || planes[i] - planes[i - 1] < step)) step = planes[i] - planes[i - 1];
  return step > 0 ? step : referenceSpacing;
}

/// Fills slice k of `mask` from the frame; false when the in-plane grids differ and it was
/// resampled with nearest neighbour (from the reference side, so every voxel gets a value).
bool sampleFrame(const SegmentFrame& frame, const glm::dvec3& slicePosition, std::size_t k, const DicomSeries& reference,
                 int rows, int columns, ImageU8& mask) {
  const Geometry& g = reference.geometry;
  if (sameInPlaneGrid(frame.plane, slicePosition, reference, rows, columns)) {
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i)
        if (frame.pixels[j * std::size_t(columns) + i]) mask.at(i, j, k) = 1;
    return true;
  }
  for (std::size_t j = 0; j < g.size[1]; ++j)
    for (std::size_t i = 0; i < g.size[0]; ++i) {
      const glm::dvec3 p = slicePosition + g.direction[0] * (double(i) * g.spacing.x) + g.direction[1] * (double(j) * g.spacing.y);
      const glm::dvec3 d = p - frame.plane.position;
      const long u = std::lround(glm::dot(d, frame.plane.row) / frame.plane.spacing.x);
      const long v = std::lround(glm::dot(d, frame.plane.column) / frame.plane.spacing.y);
      if (u >= 0 && v >= 0 && u < columns && v < rows && frame.pixels[std::size_t(v) * std::size_t(columns) + std::size_t(u)])
        mask.at(i, j, k) = 1;
    }
  return false;
}

} // namespace

ImageU8 readDicomSegMask(const SegmentationObject& object, int segmentNumber, const DicomSeries& reference,
                         std::vector<std::string>& warnings) {
  registerDicomCodecs();
  checkBelongsTo(object, reference);
  const SegmentDescription& described = findSegment(object, segmentNumber);
  const std::string segmentName = "segment " + std::to_string(segmentNumber) + " (" + described.label + ")";

  DcmFileFormat file;
  OFCondition status = file.loadFile(object.path.c_str());
  if (status.bad()) throw InputError(object.path, "DICOM SEG is corrupt or truncated (" + std::string(status.text()) + ")");
  if (!file.getDataset()->tagExists(DCM_NumberOfFrames))
    throw InputError(object.path, "DICOM SEG without NumberOfFrames (" + std::to_string(object.frameCount) +
                                      " per-frame groups): its pixel data cannot be split into frames");
  const std::unique_ptr<DcmSegmentation> segmentation = OwnedSegmentation::load(*file.getDataset(), status);
  if (status.bad() || !segmentation)
    throw InputError(object.path, "cannot read the DICOM SEG (" + std::string(status.text()) + ")");
  // BINARY frames are unpacked here from the bit stream, frame f's pixel p at bit f * rows *
  // columns + p (PS3.5 8.1.1): DCMTK 3.6.7 reads (and writes) frames whose pixel count is not a
  // multiple of 8 shifted, so its getFrame() is used for FRACTIONAL frames only.
  const Uint8* bits = nullptr;
  unsigned long bitBytes = 0;
  if (segmentation->getSegmentationType() != DcmSegTypes::ST_FRACTIONAL &&
      file.getDataset()->findAndGetUint8Array(DCM_PixelData, bits, &bitBytes).bad())
    throw InputError(object.path, "DICOM SEG without readable PixelData");
  const bool fractional = segmentation->getSegmentationType() == DcmSegTypes::ST_FRACTIONAL;
  // FRACTIONAL: inside from half the maximum on (threshold 0.5, as Segmentation.h states).
  const int maxFractional = object.maxFractionalValue > 0 ? object.maxFractionalValue : 255;
  const int rows = object.rows, columns = object.columns;
  if (rows <= 0 || columns <= 0) throw InputError(object.path, "SEG has no Rows/Columns");

  const Geometry& g = reference.geometry;
  FGInterface& groups = segmentation->getFunctionalGroups();
  const std::size_t frames = segmentation->getNumberOfFrames();
  const glm::dvec3 normal = sliceNormal(reference);
  const std::size_t frameSize = std::size_t(rows) * std::size_t(columns);

  // 1. The segment's frames: placed, checked and decoded.
  std::vector<SegmentFrame> ours;
  double worstPlaneDistance = 0.0;
  std::size_t dropped = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    auto* identification = static_cast<FGSegmentation*>(groups.get(Uint32(f), DcmFGTypes::EFG_SEGMENTATION));
    Uint16 number = 0;
    if (!identification || identification->getReferencedSegmentNumber(number).bad()) {
      if (object.segments.size() != 1)
        throw InputError(object.path, frameName(f) + " has no SegmentIdentificationSequence");
      number = Uint16(object.segments.front().number);
    }
    if (int(number) != segmentNumber) continue;
    SegmentFrame frame;
    frame.plane = framePlane(groups, f, object.path);
    if (std::abs(glm::dot(glm::cross(frame.plane.row, frame.plane.column), normal)) < 1 - 1e-4)
      throw InputError(object.path, frameName(f) + " of " + segmentName + " is not parallel to the reference slices");
    double distance = 0;
    const int k = nearestSlice(reference, frame.plane.position, &distance);
    if (k < 0)
      throw InputError(object.path, frameName(f) + " of " + segmentName + " lies off the reference slices (" +
                                        formatMillimetres(std::abs(distance)) +
                                        " from the nearest slice plane, more than half the slice spacing " +
                                        formatMillimetres(g.spacing.z) + ")");
    worstPlaneDistance = std::max(worstPlaneDistance, std::abs(distance));
    frame.along = glm::dot(frame.plane.position, normal);
    frame.pixels.assign(frameSize, 0);
    if (fractional) {
      const DcmIODTypes::Frame* stored = segmentation->getFrame(f);
      if (!stored || !stored->pixData || stored->length < frameSize)
        throw InputError(object.path, frameName(f) + " is missing from the pixel data");
      for (std::size_t p = 0; p < frameSize; ++p)
        frame.pixels[p] = 2 * int(stored->pixData[p]) >= maxFractional && stored->pixData[p] > 0;
    } else {
      const std::size_t first = f * frameSize;
      if ((first + frameSize + 7) / 8 > bitBytes)
        throw InputError(object.path, frameName(f) + " is missing from the pixel data (truncated)");
      for (std::size_t p = 0; p < frameSize; ++p) frame.pixels[p] = (bits[(first + p) / 8] >> ((first + p) % 8)) & 1;
    }
    const auto [set, outside] = pixelsOutside(frame, reference.slices[std::size_t(k)].position, g, rows, columns);
    if (set > 0 && outside == set)
      throw InputError(object.path, frameName(f) + " of " + segmentName + " lies outside the reference grid in-plane");
    dropped += outside;
    ours.push_back(std::move(frame));
  }
  if (ours.empty()) throw InputError(object.path, segmentName + " is empty (no frame holds it)");

  // 2. Every reference slice takes the frame whose plane is nearest, within half the SEG's own
  // slice spacing: nearest neighbour along the normal, so a SEG on thicker or thinner slices
  // than the reference's fills the slices it covers, and slices between sparse frames stay empty.
  const double segSpacing = segmentationSliceSpacing(groups, ours, g.spacing.z);
  ImageU8 mask(g, 0);
  bool resampledInPlane = false;
  for (std::size_t k = 0; k < reference.slices.size(); ++k) {
    const glm::dvec3 slicePosition = reference.slices[k].position;
    const double along = glm::dot(slicePosition, normal);
    const SegmentFrame* best = nullptr;
    for (const auto& frame : ours)
      if (std::abs(frame.along - along) <= 0.5 * segSpacing * (1 + 1e-6) &&
          (!best || std::abs(frame.along - along) < std::abs(best->along - along)))
        best = &frame;
    if (best) resampledInPlane = !sampleFrame(*best, slicePosition, k, reference, rows, columns, mask) || resampledInPlane;
  }
  if (resampledInPlane)
    warnings.push_back(object.path + ": SEG frames are on another in-plane grid than the reference series; " +
                       "resampled with nearest neighbour");
  if (std::abs(segSpacing - g.spacing.z) > 0.01 * g.spacing.z)
    warnings.push_back(object.path + ": SEG slice spacing " + formatMillimetres(segSpacing) + " differs from the reference's " +
                       formatMillimetres(g.spacing.z) + "; resampled with nearest neighbour along the slice normal");
  else if (worstPlaneDistance > 0.01 * g.spacing.z)
    warnings.push_back(object.path + ": frames of " + segmentName + " lie up to " + formatMillimetres(worstPlaneDistance) +
                       " from the reference slice planes; each was placed on the nearest slice");
  if (dropped > 0)
    warnings.push_back(object.path + ": " + std::to_string(dropped) + " pixels of " + segmentName +
                       " lie outside the reference grid and were dropped");
  std::size_t count = 0;
  for (auto v : mask.voxels) count += v;
  if (count == 0) throw InputError(object.path, segmentName + " is empty (no pixel set in its frames)");
  return mask;
}

} // namespace tv
