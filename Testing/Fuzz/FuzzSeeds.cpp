// Writes the small synthetic part of the seed corpus into OUT/{dicom,nifti,json,seg,rtstruct}:
// series in every encoding the writer has, NIfTI images of each stored type, the
// transfer-function presets, SEG objects on the targets' small reference series (binary,
// fractional, two segments, per-frame orientation), RT Structure Sets with contours on it,
// and Debian's pydicom SEG/RTSTRUCT test files. It needs Logic's readers and writers only
// (tv_fuzz_io), so the targets can run before the rest of Logic is built; the sample study's
// files come from FuzzSampleSeeds.cpp.
#include "Core/Error.h"
#include "FuzzSegmentation.h"
#include "IO/DicomSegWriter.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/NiftiIO.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace tv;

namespace {

/// SEG seeds on the fuzz targets' reference series: frames only where the masks hold voxels.
void writeSegSeeds(const DicomSeries& reference, const fs::path& out) {
  const Geometry& g = reference.geometry;
  ImageU8 box(g, 0), ball(g, 0);
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i) {
        const std::size_t v = i + g.size[0] * (j + g.size[1] * k);
        box.voxels[v] = i >= 2 && i < 6 && j >= 3 && j < 7 && k >= 1 && k < 3;
        const double di = double(i) - 7.5, dj = double(j) - 5.0;
        ball.voxels[v] = k < 3 && di * di + dj * dj < 6.0;
      }
  auto write = [&](const std::string& name, bool twoSegments, bool fractional, bool perFrame) {
    DicomSegDocument document = segDocumentFor(reference);
    document.uidSeed = "fuzz-seeds/" + name;
    document.fractional = fractional;
    document.perFrameOrientation = perFrame;
    document.segments.push_back(DicomSegSegment{"box"});
    addMaskFrames(document, 1, box, reference);
    if (twoSegments) {
      document.segments.push_back(DicomSegSegment{"ball", {0.0, 1.0, 0.0}, "MANUAL"});
      addMaskFrames(document, 2, ball, reference);
    }
    if (fractional)
      for (DicomSegFrame& frame : document.frames)
        for (std::uint8_t& p : frame.pixels) p = p ? 200 : 30;
    writeDicomSeg(document, (out / name).string());
  };
  write("binary.dcm", false, false, false);
  write("two-segments.dcm", true, false, false);
  write("fractional.dcm", false, true, false);
  write("per-frame-orientation.dcm", true, false, true);
}

/// An RT Structure Set (dcmdata) with one CLOSED_PLANAR polygon per ROI and slice listed.
void writeRtStructSeed(const std::string& path, const DicomSeries& reference,
                       const std::vector<std::vector<std::vector<glm::dvec3>>>& rois) {
  DcmFileFormat file;
  DcmDataset& ds = *file.getDataset();
  ds.putAndInsertString(DCM_SOPClassUID, UID_RTStructureSetStorage);
  ds.putAndInsertString(DCM_SOPInstanceUID, "2.25.314159");
  ds.putAndInsertString(DCM_Modality, "RTSTRUCT");
  ds.putAndInsertString(DCM_PatientID, "TVFUZZ");
  ds.putAndInsertString(DCM_StudyInstanceUID, reference.studyInstanceUid.c_str());
  ds.putAndInsertString(DCM_SeriesInstanceUID, "2.25.271828");
  ds.putAndInsertString(DCM_StructureSetLabel, "fuzz");
  DcmItem* frame = nullptr;
  ds.findOrCreateSequenceItem(DCM_ReferencedFrameOfReferenceSequence, frame, -2);
  frame->putAndInsertString(DCM_FrameOfReferenceUID, reference.frameOfReferenceUid.c_str());
  DcmItem* study = nullptr;
  frame->findOrCreateSequenceItem(DCM_RTReferencedStudySequence, study, -2);
  study->putAndInsertString(DCM_ReferencedSOPClassUID, "1.2.840.10008.3.1.2.3.1");
  study->putAndInsertString(DCM_ReferencedSOPInstanceUID, reference.studyInstanceUid.c_str());
  DcmItem* series = nullptr;
  study->findOrCreateSequenceItem(DCM_RTReferencedSeriesSequence, series, -2);
  series->putAndInsertString(DCM_SeriesInstanceUID, reference.seriesInstanceUid.c_str());
  for (const DicomSlice& slice : reference.slices) {
    DcmItem* image = nullptr;
    series->findOrCreateSequenceItem(DCM_ContourImageSequence, image, -2);
    image->putAndInsertString(DCM_ReferencedSOPClassUID, reference.sopClassUid.c_str());
    image->putAndInsertString(DCM_ReferencedSOPInstanceUID, slice.sopInstanceUid.c_str());
  }
  int number = 0;
  for (const auto& contours : rois) {
    const std::string roi = std::to_string(++number);
    DcmItem* item = nullptr;
    ds.findOrCreateSequenceItem(DCM_StructureSetROISequence, item, -2);
    item->putAndInsertString(DCM_ROINumber, roi.c_str());
    item->putAndInsertString(DCM_ReferencedFrameOfReferenceUID, reference.frameOfReferenceUid.c_str());
    item->putAndInsertString(DCM_ROIName, ("roi " + roi).c_str());
    item->putAndInsertString(DCM_ROIGenerationAlgorithm, "MANUAL");
    DcmItem* contourItem = nullptr;
    ds.findOrCreateSequenceItem(DCM_ROIContourSequence, contourItem, -2);
    contourItem->putAndInsertString(DCM_ReferencedROINumber, roi.c_str());
    for (const auto& points : contours) {
      DcmItem* contour = nullptr;
      contourItem->findOrCreateSequenceItem(DCM_ContourSequence, contour, -2);
      contour->putAndInsertString(DCM_ContourGeometricType, "CLOSED_PLANAR");
      contour->putAndInsertString(DCM_NumberOfContourPoints, std::to_string(points.size()).c_str());
      std::string data;
      char value[32];
      for (const auto& p : points)
        for (int a = 0; a < 3; ++a) {
          std::snprintf(value, sizeof value, "%.6g", p[a]);
          data += (data.empty() ? "" : "\\") + std::string(value);
        }
      contour->putAndInsertString(DCM_ContourData, data.c_str());
    }
    DcmItem* observation = nullptr;
    ds.findOrCreateSequenceItem(DCM_RTROIObservationsSequence, observation, -2);
    observation->putAndInsertString(DCM_ObservationNumber, roi.c_str());
    observation->putAndInsertString(DCM_ReferencedROINumber, roi.c_str());
    observation->putAndInsertString(DCM_RTROIInterpretedType, number == 1 ? "GTV" : "ORGAN");
  }
  if (file.saveFile(path.c_str(), EXS_LittleEndianExplicit).bad()) throw InputError(path, "cannot write the RTSTRUCT seed");
}

std::vector<glm::dvec3> polygon(glm::dvec3 centre, double radius, int corners) {
  std::vector<glm::dvec3> points;
  for (int p = 0; p < corners; ++p) {
    const double a = 2.0 * M_PI * p / corners;
    points.push_back(centre + radius * glm::dvec3(std::cos(a), std::sin(a), 0.0));
  }
  return points;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: tv_fuzz_seeds OUT [PYDICOM_TEST_FILES]\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* d : {"dicom", "nifti", "json", "seg", "rtstruct"}) fs::create_directories(out / d);
  Geometry g;
  g.size = {6, 5, 3};
  g.spacing = glm::dvec3(0.9, 1.1, 2.0);
  g.origin = glm::dvec3(-3, 4, 10);
  ImageF ramp(g, 0.f);
  for (std::size_t n = 0; n < ramp.voxels.size(); ++n) ramp.voxels[n] = float(n % 17) * 3.f - 20.f;
  using E = DicomWriteOptions::Encoding;
  int n = 0;
  for (E encoding : {E::LittleEndianExplicit, E::BigEndianExplicit, E::LittleEndianImplicit, E::RleLossless, E::JpegLossless})
    for (bool multiFrame : {false, true}) {
      DicomWriteOptions o;
      o.encoding = encoding;
      o.multiFrame = multiFrame;
      o.rescale = multiFrame ? DicomWriteOptions::Rescale::PerSlice : DicomWriteOptions::Rescale::Identity;
      const fs::path folder = out / "tmp" / std::to_string(n);
      writeDicomSeries(ramp, folder.string(), o);
      for (const auto& e : fs::directory_iterator(folder)) {
        fs::copy_file(e.path(), out / "dicom" / ("series" + std::to_string(n) + "-" + e.path().filename().string()));
        break; // one file per series: the fuzzer mutates one file at a time
      }
      ++n;
    }
  const DicomSeries reference = fuzz::writeSegmentationReference((out / "tmp" / "reference").string());
  writeSegSeeds(reference, out / "seg");
  // Slices of the reference lie at z = 0, 2, 4, 6 mm.
  writeRtStructSeed((out / "rtstruct" / "one-roi.dcm").string(), reference, {{polygon({0, 0, 2}, 3.5, 12)}});
  writeRtStructSeed((out / "rtstruct" / "ring-and-disc.dcm").string(), reference,
                    {{polygon({0, 0, 4}, 4.5, 16), polygon({0, 0, 4}, 1.5, 8)}, {polygon({2, 1, 0}, 2.0, 6), polygon({2, 1, 6}, 2.0, 6)}});
  // Debian's pydicom test files that are SEG or RTSTRUCT objects (the DICOM target reads the
  // whole folder itself).
  if (argc == 3)
    for (const auto& e : fs::directory_iterator(argv[2])) {
      if (!e.is_regular_file()) continue;
      try {
        if (const auto object = inspectSegmentation(e.path().string()))
          fs::copy_file(e.path(), out / (object->kind == "SEG" ? "seg" : "rtstruct") / ("pydicom-" + e.path().filename().string()));
      } catch (const InputError&) {
      }
    }
  for (const auto& e : fs::directory_iterator(fs::path(TUMORVIS_RESOURCES_DIR) / "TransferFunctions"))
    fs::copy_file(e.path(), out / "json" / e.path().filename());
  writeNifti(ramp, (out / "nifti" / "float.nii").string());
  writeNifti(ramp, (out / "nifti" / "float.nii.gz").string());
  NiftiWriteOptions compact;
  compact.compactIntegers = true;
  writeNifti(ramp, (out / "nifti" / "int16.nii").string(), compact);
  ImageU8 mask(g, 0);
  mask.voxels[7] = mask.voxels[8] = 1;
  writeNifti(mask, (out / "nifti" / "mask.nii").string());
  fs::remove_all(out / "tmp");
  return 0;
}
