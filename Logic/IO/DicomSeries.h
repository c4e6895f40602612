#pragma once
/// Plain description of one DICOM image series as found by DicomSeriesScanner: what the
/// headers say, the slices in spatial order, the geometry derived from their positions,
/// and everything odd that was noticed (warnings), before any pixel is read.
#include "Core/Geometry.h"
#include "IO/PetSuv.h"

#include <optional>

#include <string>
#include <vector>

namespace tv {

struct DicomSlice {
  std::string path;
  std::string sopInstanceUid;  ///< of the file holding this slice
  int frame = 0;               ///< frame within a multi-frame file
  glm::dvec3 position{0.0};    ///< ImagePositionPatient of this slice (LPS mm)
  double rescaleSlope = 1.0;
  double rescaleIntercept = 0.0;
  std::string acquisitionDate; ///< DA, for PET decay correction
  std::string acquisitionTime; ///< TM
};

struct DicomSeries {
  std::string uid;              ///< SeriesInstanceUID, with "#N" appended for split parts
  std::string seriesInstanceUid;
  std::string studyInstanceUid;
  std::string frameOfReferenceUid;
  std::string sopClassUid;
  std::string modality;
  std::string description;
  std::string studyDescription;
  std::string patientId;
  std::string patientName;
  std::string studyDate;
  std::string seriesDate;
  std::string seriesTime;
  std::string imageType;
  std::string transferSyntax;
  int seriesNumber = 0;
  int rows = 0;
  int columns = 0;
  int bitsAllocated = 0;
  int bitsStored = 0;
  int pixelRepresentation = 0;  ///< 0 unsigned, 1 signed (two's complement)
  std::string pixelType() const; ///< "uint8", "int16", ...
  std::vector<DicomSlice> slices; ///< sorted by position along the slice normal
  Geometry geometry;
  std::vector<std::string> warnings;
  std::optional<PetAttributes> pet; ///< PT series only
  /// The first WindowCenter/WindowWidth (0028,1050/1051) of the first slice, in rescaled
  /// values (the VOI window applies after the modality rescale); absent when missing,
  /// not finite or the width is not positive.
  std::optional<double> windowCenter, windowWidth;
};

} // namespace tv
