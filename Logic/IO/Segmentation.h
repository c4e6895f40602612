#pragma once
/// Segmentation objects found among DICOM files: DICOM Segmentation (SEG, read with DCMTK's
/// dcmseg) and RT Structure Set (RTSTRUCT, read with dcmrt). inspectSegmentation() reads what
/// a listing needs (identity, referenced series, segments); readSegmentationMask() turns one
/// segment into a 0/1 mask on the grid of the image series it belongs to.
///
/// Placement rules (both kinds): a SEG frame or an RTSTRUCT contour is placed by its position
/// in LPS against the reference series' slices, never by frame number or instance order: it
/// goes to the slice whose plane is nearest, which must be within half a slice spacing, else
/// InputError ("off the grid"). SEG frames whose in-plane grid differs from the reference
/// slice's are resampled with nearest neighbour, with a warning; along the normal each
/// reference slice takes the segment's frame nearest to it within half the SEG's own slice
/// spacing (nearest neighbour for a SEG on thicker or thinner slices, with a warning). FRACTIONAL SEG values count
/// as inside from half the MaximumFractionalValue on (threshold 0.5). RTSTRUCT CLOSED_PLANAR
/// contours are filled with the even-odd rule (a voxel is inside when its centre is inside
/// the polygon; a contour inside another makes a hole).
#include "Core/Image.h"
#include "IO/DicomSeries.h"

#include <optional>
#include <string>
#include <vector>

namespace tv {

struct SegmentDescription {
  int number = 0;              ///< SegmentNumber (SEG) or ROINumber (RTSTRUCT)
  std::string label;           ///< SegmentLabel / ROIName
  std::string algorithmType;   ///< SEG: AUTOMATIC/SEMIAUTOMATIC/MANUAL; RTSTRUCT: RTROIInterpretedType
  std::size_t frameCount = 0;  ///< SEG: frames of this segment; RTSTRUCT: CLOSED_PLANAR contours
};

struct SegmentationObject {
  std::string path;
  std::string kind;                 ///< "SEG" or "RTSTRUCT"
  std::string sopInstanceUid, seriesInstanceUid, studyInstanceUid, patientId, frameOfReferenceUid;
  std::string referencedSeriesUid;  ///< the image series it segments (may be empty when only FoR is known)
  std::vector<std::string> referencedSeriesUids; ///< all series referenced (the first is referencedSeriesUid)
  /// SOP instances it names as its source: SEG ReferencedInstanceSequence and per-frame
  /// SourceImageSequence, RTSTRUCT ContourImageSequence (for matching when no series is named).
  std::vector<std::string> referencedInstanceUids;
  std::string segmentationType;     ///< SEG: BINARY / FRACTIONAL
  int maxFractionalValue = 0;       ///< SEG FRACTIONAL: MaximumFractionalValue (100 %)
  std::string seriesDescription;
  int rows = 0, columns = 0;        ///< SEG frame size
  std::size_t frameCount = 0;       ///< SEG: NumberOfFrames (or per-frame items when it is absent)
  std::vector<SegmentDescription> segments;
};

/// SOP Class UIDs of the two kinds.
constexpr const char* kSegmentationStorageUid = "1.2.840.10008.5.1.4.1.1.66.4";
constexpr const char* kRtStructureSetStorageUid = "1.2.840.10008.5.1.4.1.1.481.3";

/// Headers only: nullopt when the file is DICOM but not a SEG/RTSTRUCT (or not DICOM); InputError when it
/// claims to be a SEG/RTSTRUCT but is corrupt/truncated.
std::optional<SegmentationObject> inspectSegmentation(const std::string& path);

/// The segment (by number) as a 0/1 mask on `reference`'s grid (reference = the scanned image series
/// it belongs to, see Logic/IO/DicomSeries.h; geometry in reference.geometry, LPS). InputError naming
/// the file when the object references another series (or another frame of reference), the segment is
/// absent or empty, frames/contours lie off the reference's slices, or the pixel data is unreadable.
ImageU8 readSegmentationMask(const SegmentationObject& object, int segmentNumber, const DicomSeries& reference,
                             std::vector<std::string>* warnings = nullptr);

/// Picks a segment by number or label ("2" or "GTV"); InputError listing the segments when absent/ambiguous.
/// An empty `numberOrLabel` picks the only segment (InputError listing them when there are several).
int selectSegment(const SegmentationObject& object, const std::string& numberOrLabel);

/// "1 Liver, 2 GTV" for messages.
std::string listSegments(const SegmentationObject& object);

} // namespace tv
