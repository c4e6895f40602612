// RTSTRUCT: CLOSED_PLANAR contours rasterised on the referenced series' slices, checked against
// lattice-point counts of discs and annuli; bad contours and foreign series refused; Debian's
// pydicom rtstruct.dcm listed as its tags say and rasterised on a series built to its geometry.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/Segmentation.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace tv;
using tv::test::TempFolder;

namespace {

const std::string kRtStructFile = "/usr/lib/python3/dist-packages/pydicom/data/test_files/rtstruct.dcm";

struct Roi {
  Roi(int n, std::string label, std::string geometricType = "CLOSED_PLANAR")
      : number(n), name(std::move(label)), type(std::move(geometricType)) {}
  int number;
  std::string name;
  std::string type;
  std::vector<std::vector<glm::dvec3>> contours;
};

DicomSeries writeSeries(const std::string& folder, const Geometry& geometry, DicomWriteOptions options = {}) {
  writeDicomSeries(test::makeVolume(geometry, [](std::size_t, std::size_t, std::size_t) { return 1.0f; }), folder, options);
  DicomScanResult scan = scanDicom(folder);
  EXPECT_EQ(scan.series.size(), 1u);
  return scan.series.front();
}

/// An RT Structure Set written with dcmdata, referencing `seriesUid` in `frameOfReferenceUid`.
void writeRtStruct(const std::string& path, const std::string& seriesUid, const std::string& frameOfReferenceUid,
                   const std::vector<Roi>& rois) {
  DcmFileFormat file;
  DcmDataset& ds = *file.getDataset();
  ds.putAndInsertString(DCM_SOPClassUID, UID_RTStructureSetStorage);
  ds.putAndInsertString(DCM_SOPInstanceUID, "2.25.1234567");
  ds.putAndInsertString(DCM_Modality, "RTSTRUCT");
  ds.putAndInsertString(DCM_PatientID, "TV0001");
  ds.putAndInsertString(DCM_StudyInstanceUID, "2.25.1111");
  ds.putAndInsertString(DCM_SeriesInstanceUID, "2.25.2222");
  ds.putAndInsertString(DCM_StructureSetLabel, "test");
  DcmItem* frame = nullptr;
  ds.findOrCreateSequenceItem(DCM_ReferencedFrameOfReferenceSequence, frame, -2);
  frame->putAndInsertString(DCM_FrameOfReferenceUID, frameOfReferenceUid.c_str());
  DcmItem* study = nullptr;
  frame->findOrCreateSequenceItem(DCM_RTReferencedStudySequence, study, -2);
  study->putAndInsertString(DCM_ReferencedSOPClassUID, "1.2.840.10008.3.1.2.3.1");
  study->putAndInsertString(DCM_ReferencedSOPInstanceUID, "2.25.1111");
  DcmItem* series = nullptr;
  study->findOrCreateSequenceItem(DCM_RTReferencedSeriesSequence, series, -2);
  series->putAndInsertString(DCM_SeriesInstanceUID, seriesUid.c_str());
  for (const Roi& roi : rois) {
    DcmItem* item = nullptr;
    ds.findOrCreateSequenceItem(DCM_StructureSetROISequence, item, -2);
    item->putAndInsertString(DCM_ROINumber, std::to_string(roi.number).c_str());
    item->putAndInsertString(DCM_ReferencedFrameOfReferenceUID, frameOfReferenceUid.c_str());
    item->putAndInsertString(DCM_ROIName, roi.name.c_str());
    item->putAndInsertString(DCM_ROIGenerationAlgorithm, "MANUAL");
    DcmItem* contourItem = nullptr;
    ds.findOrCreateSequenceItem(DCM_ROIContourSequence, contourItem, -2);
    contourItem->putAndInsertString(DCM_ReferencedROINumber, std::to_string(roi.number).c_str());
    for (const auto& points : roi.contours) {
      DcmItem* contour = nullptr;
      contourItem->findOrCreateSequenceItem(DCM_ContourSequence, contour, -2);
      contour->putAndInsertString(DCM_ContourGeometricType, roi.type.c_str());
      contour->putAndInsertString(DCM_NumberOfContourPoints, std::to_string(points.size()).c_str());
      std::string data;
      char value[32];
      for (const auto& p : points)
        for (int a = 0; a < 3; ++a) {
          std::snprintf(value, sizeof value, "%.8g", p[a]);
          data += (data.empty() ? "" : "\\") + std::string(value);
        }
      contour->putAndInsertString(DCM_ContourData, data.c_str());
    }
    DcmItem* observation = nullptr;
    ds.findOrCreateSequenceItem(DCM_RTROIObservationsSequence, observation, -2);
    observation->putAndInsertString(DCM_ObservationNumber, std::to_string(roi.number).c_str());
    observation->putAndInsertString(DCM_ReferencedROINumber, std::to_string(roi.number).c_str());
    observation->putAndInsertString(DCM_RTROIInterpretedType, "GTV");
    observation->putAndInsertString(DCM_ROIInterpreter, "");
  }
  ASSERT_TRUE(file.saveFile(path.c_str(), EXS_LittleEndianExplicit).good());
}

std::vector<glm::dvec3> circle(glm::dvec3 centre, double radius, int points = 720) {
  std::vector<glm::dvec3> contour;
  for (int p = 0; p < points; ++p) {
    const double a = 2.0 * M_PI * p / points;
    contour.push_back(centre + radius * glm::dvec3(std::cos(a), std::sin(a), 0.0));
  }
  return contour;
}

/// Lattice points (x, y integer, |x|,|y| <= half) with inner^2 <= x^2 + y^2 < outer^2: the truth for
/// a disc (inner 0) or an annulus whose circles pass through no lattice point.
std::size_t latticePoints(double inner, double outer, int half) {
  std::size_t n = 0;
  for (int y = -half; y <= half; ++y)
    for (int x = -half; x <= half; ++x) {
      const double s = double(x * x + y * y);
      n += s >= inner * inner && s < outer * outer;
    }
  return n;
}

std::size_t countSlice(const ImageU8& mask, std::size_t k) {
  const std::size_t size = mask.geometry.size[0] * mask.geometry.size[1];
  std::size_t n = 0;
  for (std::size_t v = k * size; v < (k + 1) * size; ++v) n += mask.voxels[v];
  return n;
}

/// 41 x 41 x 3 voxels of 1 mm centred on (0, 0): lattice points are voxel centres; slices at z 0, 1, 2.
Geometry latticeGeometry() { return test::makeGeometry(41, 41, 3, glm::dvec3(1.0), {-20.0, -20.0, 0.0}); }

} // namespace

TEST(RtStruct, A_contour_inside_another_cuts_a_hole_by_the_even_odd_rule) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", latticeGeometry());
  Roi annulus{1, "ring"}, disc{2, "disc"};
  // Radii 10.5 and 4.5 pass no lattice point by more than 0.01 mm; the 720-gon strays 1e-4 mm inside.
  annulus.contours = {circle({0, 0, 1}, 10.5), circle({0, 0, 1}, 4.5)};
  disc.contours = {circle({0, 0, 2}, 10.5)};
  writeRtStruct(folder / "rt.dcm", series.seriesInstanceUid, series.frameOfReferenceUid, {annulus, disc});
  const auto object = inspectSegmentation(folder / "rt.dcm");
  ASSERT_TRUE(object.has_value());
  EXPECT_EQ(object->kind, "RTSTRUCT");
  EXPECT_EQ(object->referencedSeriesUid, series.seriesInstanceUid);
  ASSERT_EQ(object->segments.size(), 2u);
  EXPECT_EQ(object->segments[0].label, "ring");
  EXPECT_EQ(object->segments[0].frameCount, 2u);
  EXPECT_EQ(selectSegment(*object, "disc"), 2);

  const ImageU8 ring = readSegmentationMask(*object, 1, series);
  EXPECT_EQ(countSlice(ring, 0), 0u);
  EXPECT_EQ(countSlice(ring, 1), latticePoints(4.5, 10.5, 20));
  EXPECT_EQ(countSlice(ring, 2), 0u);
  EXPECT_EQ(ring.at(20, 20, 1), 0); // the centre is in the hole
  EXPECT_EQ(ring.at(20 + 7, 20, 1), 1);
  const ImageU8 full = readSegmentationMask(*object, 2, series);
  EXPECT_EQ(countSlice(full, 2), latticePoints(0, 10.5, 20));
  EXPECT_EQ(countSlice(full, 1), 0u);
}

TEST(RtStruct, Contours_off_every_slice_plane_or_across_slices_are_refused) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", latticeGeometry());
  Roi beyond{1, "beyond"}, across{2, "across"}, points{3, "marker", "POINT"};
  beyond.contours = {circle({0, 0, 2.6}, 5)}; // 0.6 mm beyond the last slice: more than half of 1 mm
  across.contours = {{{-3, -3, 0}, {3, -3, 0}, {3, 3, 1}, {-3, 3, 1}}};
  points.contours = {{{0, 0, 1}}};
  writeRtStruct(folder / "rt.dcm", series.seriesInstanceUid, series.frameOfReferenceUid, {beyond, across, points});
  const auto object = inspectSegmentation(folder / "rt.dcm");
  ASSERT_TRUE(object.has_value());
  const std::string off = test::inputErrorOf([&] { readSegmentationMask(*object, 1, series); });
  EXPECT_EQ(off.rfind(folder / "rt.dcm: ", 0), 0u) << off;
  EXPECT_NE(off.find("lies off every slice plane"), std::string::npos) << off;
  EXPECT_NE(test::inputErrorOf([&] { readSegmentationMask(*object, 2, series); }).find("not in one slice plane"), std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { readSegmentationMask(*object, 3, series); }).find("empty"), std::string::npos);
}

TEST(RtStruct, A_contour_vertex_far_off_the_grid_fills_to_the_grid_edge_and_a_non_finite_one_is_refused) {
  // Found by the rtstruct fuzz campaign: a vertex at 1e115 mm gave a row crossing no integer
  // holds (undefined behaviour in the conversion, which the sanitized build reports); it is
  // clamped to the row first.
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", latticeGeometry());
  Roi far{1, "far"}, nan{2, "nan"};
  far.contours = {{{-3.5, -3.5, 1}, {1e115, 0, 1}, {-3.5, 3.5, 1}}};
  nan.contours = {{{-3, -3, 1}, {std::nan(""), 0, 1}, {-3, 3, 1}}};
  writeRtStruct(folder / "rt.dcm", series.seriesInstanceUid, series.frameOfReferenceUid, {far, nan});
  const auto object = inspectSegmentation(folder / "rt.dcm");
  ASSERT_TRUE(object.has_value());
  const ImageU8 mask = readSegmentationMask(*object, 1, series);
  EXPECT_EQ(mask.at(20 - 4, 20, 1), 0); // left of the contour's edge at x = -3.5
  EXPECT_EQ(mask.at(20 - 3, 20, 1), 1);
  EXPECT_EQ(mask.at(40, 20, 1), 1); // the row is filled to the last column
  EXPECT_EQ(mask.at(20, 20 + 5, 1), 0); // beyond the contour's y extent
  const std::string message = test::inputErrorOf([&] { readSegmentationMask(*object, 2, series); });
  EXPECT_EQ(message.rfind(folder / "rt.dcm: ", 0), 0u) << message;
  EXPECT_NE(message.find("not a finite number"), std::string::npos) << message;
}

TEST(RtStruct, A_structure_set_of_another_series_is_refused) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", latticeGeometry());
  Roi disc{1, "disc"};
  disc.contours = {circle({0, 0, 1}, 5)};
  writeRtStruct(folder / "rt.dcm", "2.25.999", series.frameOfReferenceUid, {disc});
  const auto object = inspectSegmentation(folder / "rt.dcm");
  ASSERT_TRUE(object.has_value());
  EXPECT_NE(test::inputErrorOf([&] { readSegmentationMask(*object, 1, series); }).find("references series 2.25.999"),
            std::string::npos);
}

TEST(RtStruct, Pydicom_rtstruct_is_listed_as_its_tags_say_and_rasterised_on_a_matching_series) {
  const auto object = inspectSegmentation(kRtStructFile);
  ASSERT_TRUE(object.has_value());
  EXPECT_EQ(object->kind, "RTSTRUCT");
  EXPECT_EQ(object->referencedSeriesUid, "1.2.826.0.1.3680043.8.498.2010020400001.2.1.1");
  EXPECT_EQ(object->frameOfReferenceUid, "1.2.826.0.1.3680043.8.498.2010020400001.2");
  EXPECT_EQ(object->patientId, "tPhantom30sep");
  ASSERT_EQ(object->segments.size(), 3u);
  const std::string names[] = {"patient", "Isocenter 1", "Isocenter 2"};
  const std::string types[] = {"EXTERNAL", "ISOCENTER", "ISOCENTER"};
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(object->segments[std::size_t(r)].number, r + 1);
    EXPECT_EQ(object->segments[std::size_t(r)].label, names[r]);
    EXPECT_EQ(object->segments[std::size_t(r)].algorithmType, types[r]);
  }
  EXPECT_EQ(object->segments[0].frameCount, 3u);
  EXPECT_EQ(object->segments[1].frameCount, 0u); // a POINT

  // "patient" is the rectangle x -200..200, y -150..150 on z -200, -190, -180: a 10 mm grid whose
  // centres sit 5 mm inside it (and one column/row outside on each side) has 40 x 30 inside per slice.
  TempFolder folder;
  DicomWriteOptions options;
  options.seriesInstanceUid = object->referencedSeriesUid;
  options.frameOfReferenceUid = object->frameOfReferenceUid;
  const DicomSeries series =
      writeSeries(folder / "series", test::makeGeometry(42, 32, 3, glm::dvec3(10.0), {-205.0, -155.0, -200.0}), options);
  const ImageU8 mask = readSegmentationMask(*object, 1, series);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(countSlice(mask, k), 40u * 30u) << "slice " << k;
  EXPECT_EQ(mask.at(0, 0, 0), 0);
  EXPECT_EQ(mask.at(1, 1, 0), 1);
}
