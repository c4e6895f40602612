#include "IO/DicomSeriesWriter.h"

#include "Core/Error.h"
#include "IO/DicomAttributes.h"
#include "IO/DicomCodecs.h"
#include "IO/DicomUid.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmjpeg/djrplol.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace tv {

namespace {

std::string joinDecimals(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : "\\") + dicom::decimalText(std::abs(v) < 1e-12 ? 0.0 : v);
  return out;
}

struct Scaling {
  double slope = 1.0, intercept = 0.0;
};

Scaling chooseScaling(const float* begin, const float* end, const DicomWriteOptions& o) {
  Scaling s;
  if (o.rescale == DicomWriteOptions::Rescale::Identity || begin == end) return s;
  const auto [lo, hi] = std::minmax_element(begin, end);
  const double minV = *lo, maxV = *hi;
  const double typeMax = o.bitsAllocated == 8 ? (o.signedPixels ? 127.0 : 255.0) : (o.signedPixels ? 32767.0 : 65535.0);
  if (o.signedPixels) {
    const double m = std::max(std::abs(minV), std::abs(maxV));
    s.slope = m > 0 ? m / typeMax : 1.0;
  } else {
    s.intercept = minV;
    s.slope = maxV > minV ? (maxV - minV) / typeMax : 1.0;
  }
  // Store slope and intercept as the DS text the reader will see, so rounding agrees.
  s.slope = std::stod(dicom::decimalText(s.slope));
  s.intercept = std::stod(dicom::decimalText(s.intercept));
  return s;
}

template <typename Raw>
std::vector<Raw> quantize(const float* begin, std::size_t count, const Scaling& s) {
  std::vector<Raw> raw(count);
  const double lo = double(std::numeric_limits<Raw>::min()), hi = double(std::numeric_limits<Raw>::max());
  for (std::size_t i = 0; i < count; ++i) {
    const double v = std::round((double(begin[i]) - s.intercept) / s.slope);
    raw[i] = Raw(std::clamp(v, lo, hi));
  }
  return raw;
}

void putPixels(DcmItem& ds, const float* plane, std::size_t count, const Scaling& s, const DicomWriteOptions& o) {
  if (o.bitsAllocated == 8) {
    if (o.signedPixels) {
      auto raw = quantize<std::int8_t>(plane, count, s);
      ds.putAndInsertUint8Array(DCM_PixelData, reinterpret_cast<const Uint8*>(raw.data()), count);
    } else {
      auto raw = quantize<std::uint8_t>(plane, count, s);
      ds.putAndInsertUint8Array(DCM_PixelData, raw.data(), count);
    }
  } else if (o.signedPixels) {
    auto raw = quantize<std::int16_t>(plane, count, s);
    ds.putAndInsertUint16Array(DCM_PixelData, reinterpret_cast<const Uint16*>(raw.data()), count);
  } else {
    auto raw = quantize<std::uint16_t>(plane, count, s);
    ds.putAndInsertUint16Array(DCM_PixelData, raw.data(), count);
  }
}

E_TransferSyntax transferSyntaxOf(DicomWriteOptions::Encoding e) {
  switch (e) {
  case DicomWriteOptions::Encoding::BigEndianExplicit: return EXS_BigEndianExplicit;
  case DicomWriteOptions::Encoding::LittleEndianImplicit: return EXS_LittleEndianImplicit;
  case DicomWriteOptions::Encoding::RleLossless: return EXS_RLELossless;
  case DicomWriteOptions::Encoding::JpegLossless: return EXS_JPEGProcess14SV1;
  default: return EXS_LittleEndianExplicit;
  }
}

void putCommon(DcmItem& ds, const DicomWriteOptions& o, const std::string& study, const std::string& series,
               const std::string& frame, const Image<float>& image) {
  ds.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 100");
  ds.putAndInsertString(DCM_SOPClassUID, o.sopClassUid.c_str());
  ds.putAndInsertString(DCM_Modality, o.modality.c_str());
  ds.putAndInsertString(DCM_PatientName, o.patientName.c_str());
  ds.putAndInsertString(DCM_PatientID, o.patientId.c_str());
  ds.putAndInsertString(DCM_PatientBirthDate, o.patientBirthDate.c_str());
  ds.putAndInsertString(DCM_PatientSex, o.patientSex.c_str());
  if (o.patientWeightKg > 0) ds.putAndInsertString(DCM_PatientWeight, dicom::decimalText(o.patientWeightKg).c_str());
  ds.putAndInsertString(DCM_StudyInstanceUID, study.c_str());
  ds.putAndInsertString(DCM_SeriesInstanceUID, series.c_str());
  ds.putAndInsertString(DCM_FrameOfReferenceUID, frame.c_str());
  ds.putAndInsertString(DCM_StudyDate, o.studyDate.c_str());
  ds.putAndInsertString(DCM_StudyTime, o.studyTime.c_str());
  ds.putAndInsertString(DCM_SeriesDate, o.seriesDate.c_str());
  ds.putAndInsertString(DCM_SeriesTime, o.seriesTime.c_str());
  ds.putAndInsertString(DCM_AcquisitionDate, o.seriesDate.c_str());
  ds.putAndInsertString(DCM_AcquisitionTime, o.seriesTime.c_str());
  ds.putAndInsertString(DCM_StudyDescription, o.studyDescription.c_str());
  ds.putAndInsertString(DCM_SeriesDescription, o.seriesDescription.c_str());
  ds.putAndInsertString(DCM_StudyID, o.studyId.c_str());
  ds.putAndInsertString(DCM_AccessionNumber, "");
  ds.putAndInsertString(DCM_ReferringPhysicianName, "");
  ds.putAndInsertString(DCM_SeriesNumber, std::to_string(o.seriesNumber).c_str());
  ds.putAndInsertString(DCM_BodyPartExamined, o.bodyPartExamined.c_str());
  // PET and NM state the position as codes (NM/PET Patient Orientation module) instead.
  if (o.modality != "PT" && o.modality != "NM") ds.putAndInsertString(DCM_PatientPosition, o.patientPosition.c_str());
  ds.putAndInsertString(DCM_Manufacturer, o.manufacturer.c_str());
  ds.putAndInsertString(DCM_ManufacturerModelName, o.manufacturerModelName.c_str());
  if (o.windowWidth > 0) {
    ds.putAndInsertString(DCM_WindowCenter, dicom::decimalText(o.windowCenter).c_str());
    ds.putAndInsertString(DCM_WindowWidth, dicom::decimalText(o.windowWidth).c_str());
  }
  const std::string imageType = !o.imageType.empty() ? o.imageType
                                : o.modality == "MR" ? "ORIGINAL\\PRIMARY\\OTHER" : "ORIGINAL\\PRIMARY";
  ds.putAndInsertString(DCM_ImageType, imageType.c_str());
  // The slices of one series are acquired together: content date/time are the series'.
  ds.putAndInsertString(DCM_ContentDate, o.seriesDate.c_str());
  ds.putAndInsertString(DCM_ContentTime, o.seriesTime.c_str());
  ds.putAndInsertString(DCM_PositionReferenceIndicator, "");
  ds.putAndInsertUint16(DCM_SamplesPerPixel, 1);
  ds.putAndInsertString(DCM_PhotometricInterpretation, "MONOCHROME2");
  ds.putAndInsertUint16(DCM_Rows, Uint16(image.geometry.size[1]));
  ds.putAndInsertUint16(DCM_Columns, Uint16(image.geometry.size[0]));
  ds.putAndInsertUint16(DCM_BitsAllocated, Uint16(o.bitsAllocated));
  ds.putAndInsertUint16(DCM_BitsStored, Uint16(o.bitsAllocated));
  ds.putAndInsertUint16(DCM_HighBit, Uint16(o.bitsAllocated - 1));
  ds.putAndInsertUint16(DCM_PixelRepresentation, o.signedPixels ? 1 : 0);
}

std::string orientationText(const Geometry& g) {
  const glm::dvec3 r = g.direction[0], c = g.direction[1];
  return joinDecimals({r.x, r.y, r.z, c.x, c.y, c.z});
}

std::string positionText(const Geometry& g, std::size_t k) {
  const glm::dvec3 p = g.indexToWorld(glm::dvec3(0, 0, double(k)));
  return joinDecimals({p.x, p.y, p.z});
}

void save(DcmFileFormat& file, const std::string& path, const DicomWriteOptions& o) {
  const E_TransferSyntax xfer = transferSyntaxOf(o.encoding);
  DcmDataset* ds = file.getDataset();
  if (DcmXfer(xfer).isEncapsulated()) {
    DJ_RPLossless losslessParams;
    const OFCondition c = ds->chooseRepresentation(xfer, xfer == EXS_JPEGProcess14SV1 ? &losslessParams : nullptr);
    if (c.bad() || !ds->canWriteXfer(xfer))
      throw InputError(path, std::string("cannot encode as ") + DcmXfer(xfer).getXferName() + " (" + c.text() + ")");
  }
  const OFCondition status = file.saveFile(path.c_str(), xfer);
  if (status.bad()) throw InputError(path, std::string("cannot write DICOM file (") + status.text() + ")");
}

} // namespace

void writeDicomSeries(const ImageF& image, const std::string& folder, const DicomWriteOptions& o,
                      ProgressReporter& progress) {
  registerDicomCodecs();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(folder, "cannot create folder (" + ec.message() + ")");
  const Geometry& g = image.geometry;
  const std::string study = o.studyInstanceUid.empty() ? uidFromSeed(o.uidSeed + "/study") : o.studyInstanceUid;
  const std::string series = o.seriesInstanceUid.empty() ? uidFromSeed(o.uidSeed + "/series") : o.seriesInstanceUid;
  const std::string frame = o.frameOfReferenceUid.empty() ? uidFromSeed(o.uidSeed + "/frame") : o.frameOfReferenceUid;
  const std::size_t planePixels = g.size[0] * g.size[1];
  const Scaling seriesScaling = chooseScaling(image.voxels.data(), image.voxels.data() + image.voxels.size(), o);
  auto scalingOf = [&](std::size_t k) {
    if (o.rescale != DicomWriteOptions::Rescale::PerSlice) return seriesScaling;
    const float* p = image.voxels.data() + k * planePixels;
    return chooseScaling(p, p + planePixels, o);
  };
  const std::string pixelSpacing = joinDecimals({g.spacing.y, g.spacing.x});

  if (o.multiFrame) {
    DcmFileFormat file;
    DcmDataset& ds = *file.getDataset();
    putCommon(ds, o, study, series, frame, image);
    ds.putAndInsertString(DCM_SOPInstanceUID, uidFromSeed(o.uidSeed + "/multiframe").c_str());
    ds.putAndInsertString(DCM_InstanceNumber, "1");
    ds.putAndInsertString(DCM_NumberOfFrames, std::to_string(g.size[2]).c_str());
    DcmItem* shared = nullptr;
    ds.findOrCreateSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, 0);
    DcmItem* measures = nullptr;
    shared->findOrCreateSequenceItem(DCM_PixelMeasuresSequence, measures, 0);
    measures->putAndInsertString(DCM_PixelSpacing, pixelSpacing.c_str());
    measures->putAndInsertString(DCM_SliceThickness, dicom::decimalText(g.spacing.z).c_str());
    DcmItem* orientation = nullptr;
    shared->findOrCreateSequenceItem(DCM_PlaneOrientationSequence, orientation, 0);
    orientation->putAndInsertString(DCM_ImageOrientationPatient, orientationText(g).c_str());
    for (std::size_t k = 0; k < g.size[2]; ++k) {
      DcmItem* perFrame = nullptr;
      ds.findOrCreateSequenceItem(DCM_PerFrameFunctionalGroupsSequence, perFrame, long(k));
      DcmItem* position = nullptr;
      perFrame->findOrCreateSequenceItem(DCM_PlanePositionSequence, position, 0);
      position->putAndInsertString(DCM_ImagePositionPatient, positionText(g, k).c_str());
      DcmItem* transform = nullptr;
      perFrame->findOrCreateSequenceItem(DCM_PixelValueTransformationSequence, transform, 0);
      transform->putAndInsertString(DCM_RescaleSlope, dicom::decimalText(seriesScaling.slope).c_str());
      transform->putAndInsertString(DCM_RescaleIntercept, dicom::decimalText(seriesScaling.intercept).c_str());
      transform->putAndInsertString(DCM_RescaleType, "US");
    }
    putPixels(ds, image.voxels.data(), image.voxels.size(), seriesScaling, o);
    if (o.extraAttributes) o.extraAttributes(ds, -1);
    save(file, (fs::path(folder) / (o.fileNamePrefix + "0001.dcm")).string(), o);
    progress.step(1.0, "writing " + o.seriesDescription);
    return;
  }

  for (std::size_t k = 0; k < g.size[2]; ++k) {
    if (k % 8 == 0) progress.step(double(k) / double(g.size[2]), "writing " + o.seriesDescription);
    DcmFileFormat file;
    DcmDataset& ds = *file.getDataset();
    putCommon(ds, o, study, series, frame, image);
    ds.putAndInsertString(DCM_SOPInstanceUID, uidFromSeed(o.uidSeed + "/instance/" + std::to_string(k)).c_str());
    ds.putAndInsertString(DCM_InstanceNumber, std::to_string(k + 1).c_str());
    ds.putAndInsertString(DCM_ImagePositionPatient, positionText(g, k).c_str());
    ds.putAndInsertString(DCM_ImageOrientationPatient, orientationText(g).c_str());
    ds.putAndInsertString(DCM_PixelSpacing, pixelSpacing.c_str());
    ds.putAndInsertString(DCM_SliceThickness, dicom::decimalText(g.spacing.z).c_str());
    ds.putAndInsertString(DCM_SpacingBetweenSlices, dicom::decimalText(g.spacing.z).c_str());
    const glm::dvec3 p = g.indexToWorld(glm::dvec3(0, 0, double(k)));
    ds.putAndInsertString(DCM_SliceLocation, dicom::decimalText(glm::dot(p, glm::cross(g.direction[0], g.direction[1]))).c_str());
    const Scaling s = scalingOf(k);
    // The MR Image IOD has no rescale (PET's sits in its PET Image module, CT's in CT Image):
    // for MR it is written only when the values need it, as scanners that scale MR do.
    if (o.modality != "MR" || o.rescale != DicomWriteOptions::Rescale::Identity) {
      ds.putAndInsertString(DCM_RescaleSlope, dicom::decimalText(s.slope).c_str());
      ds.putAndInsertString(DCM_RescaleIntercept, dicom::decimalText(s.intercept).c_str());
    }
    if (o.modality != "MR" && o.modality != "PT") ds.putAndInsertString(DCM_RescaleType, "US");
    if (o.modality == "MR") putMrImageModule(ds, o.mr);
    if (o.modality == "PT") putPetModules(ds, o.pet, o.seriesDate, o.seriesTime, int(k) + 1, int(g.size[2]));
    putPixels(ds, image.voxels.data() + k * planePixels, planePixels, s, o);
    if (o.extraAttributes) o.extraAttributes(ds, int(k));
    char name[64];
    std::snprintf(name, sizeof name, "%s%04zu.dcm", o.fileNamePrefix.c_str(), k + 1);
    save(file, (fs::path(folder) / name).string(), o);
  }
  progress.step(1.0, "writing " + o.seriesDescription);
}

} // namespace tv
