#pragma once
/// Writes DICOM Segmentation objects with DCMTK's dcmseg: a document describes the frame grid,
/// the segments (label, colour, SNOMED CT category "Morphologically Altered Structure" and type
/// "Neoplasm"), the frames (segment, LPS position, pixels) and the series they were derived from.
/// segDocumentFor() and addMaskFrames() build a document from masks on a scanned series' grid
/// (only the frames that hold a segment); tests build documents by hand (shuffled, sparse,
/// fractional, off-grid frames) and write them through the same writeDicomSeg().
#include "Core/Image.h"
#include "IO/DicomSeries.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tv {

struct DicomSegSegment {
  std::string label;
  glm::dvec3 rgb{1.0, 0.0, 0.0};            ///< 0..1, written as RecommendedDisplayCIELabValue
  std::string algorithmType = "AUTOMATIC";  ///< AUTOMATIC, SEMIAUTOMATIC or MANUAL
  std::string algorithmName = "Tumorvis";
};

struct DicomSegFrame {
  int segment = 1;                    ///< 1-based index into DicomSegDocument::segments
  glm::dvec3 position{0.0};           ///< ImagePositionPatient (LPS mm) of the first pixel
  std::vector<std::uint8_t> pixels;   ///< rows x columns, row by row; BINARY: 0 / non-zero
  std::string sourceInstanceUid;      ///< the image this frame was derived from (may be empty)
};

struct DicomSegDocument {
  int rows = 0, columns = 0;
  glm::dvec3 rowDirection{1, 0, 0}, columnDirection{0, 1, 0};
  glm::dvec2 pixelSpacing{1.0, 1.0};  ///< along a row (between columns), along a column (between rows)
  double sliceThickness = 1.0;
  bool fractional = false;            ///< FRACTIONAL (PROBABILITY) instead of BINARY
  int maxFractionalValue = 255;
  std::vector<DicomSegSegment> segments;
  std::vector<DicomSegFrame> frames;  ///< written in this order
  std::string sourceImagePath;        ///< patient, study and frame of reference are copied from it
  std::string referencedSeriesUid;    ///< ReferencedSeriesSequence
  std::string referencedSopClassUid;
  std::vector<std::string> referencedInstanceUids;
  std::string seriesDescription = "Tumorvis segmentation";
  int seriesNumber = 900;
  std::string uidSeed;                ///< seeds the SEG's series and instance UIDs (deterministic output)
};

/// Grid, source image and references of `reference`; no segments, no frames.
DicomSegDocument segDocumentFor(const DicomSeries& reference);

/// Adds `segment`'s frames for the slices of `mask` (on reference.geometry) that hold a voxel.
void addMaskFrames(DicomSegDocument& document, int segment, const ImageU8& mask, const DicomSeries& reference);

/// Writes atomically (PendingFile). InputError when the document is inconsistent or DCMTK
/// refuses it (the message carries DCMTK's reason).
void writeDicomSeg(const DicomSegDocument& document, const std::string& path);

} // namespace tv
