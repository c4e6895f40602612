#pragma once
/// Writes a float volume as a DICOM series (one file per slice, or one multi-frame file),
/// with patient/study/series identity, equipment, full geometry, integer pixels with a
/// rescale chosen per series or per slice, and for single-frame MR and PET the modality's
/// acquisition modules: a single-frame MR or PET series validates without error against
/// its IOD (dciodvfy). Used by the sample-study generator and by test fixtures.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/DicomAcquisition.h"

#include <functional>
#include <string>

class DcmItem;

namespace tv {

struct DicomWriteOptions {
  enum class Rescale { Identity, PerSeries, PerSlice };
  enum class Encoding { LittleEndianExplicit, BigEndianExplicit, LittleEndianImplicit, RleLossless, JpegLossless };

  std::string sopClassUid = "1.2.840.10008.5.1.4.1.1.4"; ///< MR Image Storage
  std::string modality = "MR";
  std::string patientName = "Tumorvis^Sample";
  std::string patientId = "TV0001";
  std::string patientBirthDate = "19700101";
  std::string patientSex = "O";
  double patientWeightKg = 0;       ///< PatientWeight (0010,1030); 0: not written
  std::string studyInstanceUid;  ///< empty: derived from uidSeed
  std::string seriesInstanceUid; ///< empty: derived from uidSeed
  std::string frameOfReferenceUid;
  std::string studyDate = "20260101", studyTime = "090000";
  std::string seriesDate = "20260101", seriesTime = "091000";
  std::string studyDescription = "Tumorvis sample";
  std::string seriesDescription = "T1";
  std::string studyId = "1";
  int seriesNumber = 1;
  std::string imageType;            ///< empty: ORIGINAL\PRIMARY, and \OTHER for MR (value 3 required there)
  std::string bodyPartExamined = "HEAD";
  std::string patientPosition = "HFS"; ///< head first supine (not written for PT: coded there)
  std::string manufacturer = "Tumorvis", manufacturerModelName = "DicomSeriesWriter";
  MrAcquisition mr;                 ///< written when modality is MR (single-frame)
  PetAcquisition pet;               ///< written when modality is PT (single-frame)
  std::string uidSeed = "tumorvis"; ///< seed of all generated UIDs
  bool signedPixels = true;         ///< int16 (true) or uint16
  int bitsAllocated = 16;           ///< 8 or 16
  Rescale rescale = Rescale::Identity;
  Encoding encoding = Encoding::LittleEndianExplicit;
  bool multiFrame = false;          ///< one file with per-frame functional groups
  std::string fileNamePrefix = "IM";
  /// WindowCenter/WindowWidth (VOI LUT module, rescaled values) of every slice; written when
  /// the width is > 0.
  double windowCenter = 0, windowWidth = 0;
  /// Called for every slice's dataset (single-frame) or once (multi-frame, slice -1).
  std::function<void(DcmItem& dataset, int slice)> extraAttributes;
};

/// Writes into `folder` (created). Throws InputError when the folder cannot be written.
void writeDicomSeries(const ImageF& image, const std::string& folder, const DicomWriteOptions& options,
                      ProgressReporter& progress = silentProgress());

} // namespace tv
