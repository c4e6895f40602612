// DICOM SEG and RTSTRUCT: synthetic objects written here (dcmseg through DicomSegWriter,
// RTSTRUCT with dcmdata) over small synthetic DICOM series, read back onto the series' grid;
// real objects from Debian's python3-pydicom test files listed as their tags say.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "IO/DicomSegWriter.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/Segmentation.h"
#include "IO/TumorIndexSeg.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace tv;
using tv::test::TempFolder;

namespace {

const std::string kPydicomFiles = "/usr/lib/python3/dist-packages/pydicom/data/test_files/";

/// Writes a small MR series with `geometry` into `folder` and returns it as scanned.
DicomSeries writeSeries(const std::string& folder, const Geometry& geometry, const std::string& seed = "seg-test") {
  DicomWriteOptions options;
  options.uidSeed = seed;
  writeDicomSeries(test::makeVolume(geometry, [](std::size_t i, std::size_t j, std::size_t k) { return float(i + j + k); }),
                   folder, options);
  DicomScanResult scan = scanDicom(folder);
  EXPECT_EQ(scan.series.size(), 1u);
  return scan.series.front();
}

/// 11 x 9 pixels per slice: 99 bits, so packed BINARY frames do not start on byte boundaries.
Geometry smallGeometry() { return test::makeGeometry(11, 9, 8, {1.0, 1.25, 2.0}, {-5.0, 3.0, 10.0}); }

ImageU8 ballMask(const Geometry& g, glm::dvec3 centre, double radius, std::size_t firstSlice, std::size_t lastSlice) {
  ImageU8 mask(g, 0);
  for (std::size_t k = firstSlice; k <= lastSlice; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i)
        if (glm::length(glm::dvec3(i, j, k) - centre) <= radius) mask.at(i, j, k) = 1;
  return mask;
}

std::size_t countSet(const ImageU8& mask) {
  std::size_t n = 0;
  for (auto v : mask.voxels) n += v != 0;
  return n;
}

std::size_t countDifferences(const ImageU8& a, const ImageU8& b) {
  std::size_t n = 0;
  for (std::size_t v = 0; v < a.voxels.size(); ++v) n += (a.voxels[v] != 0) != (b.voxels[v] != 0);
  return n;
}

DicomSegSegment segment(const std::string& label) {
  DicomSegSegment s;
  s.label = label;
  return s;
}

SegmentationObject writeAndInspect(const DicomSegDocument& document, const std::string& path) {
  writeDicomSeg(document, path);
  auto object = inspectSegmentation(path);
  EXPECT_TRUE(object.has_value());
  return object ? *object : SegmentationObject{};
}

} // namespace

TEST(DicomSeg, Sparse_frames_in_shuffled_order_are_placed_by_position_and_give_back_every_voxel) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  const ImageU8 mask = ballMask(series.geometry, {5, 4, 4}, 2.6, 2, 6); // slices 0, 1, 7 hold nothing
  DicomSegDocument document = segDocumentFor(series);
  document.segments.push_back(segment("GTV"));
  addMaskFrames(document, 1, mask, series);
  ASSERT_EQ(document.frames.size(), 5u);
  std::mt19937 random(7);
  std::shuffle(document.frames.begin(), document.frames.end(), random);
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  EXPECT_EQ(object.kind, "SEG");
  EXPECT_EQ(object.segmentationType, "BINARY");
  EXPECT_EQ(object.referencedSeriesUid, series.seriesInstanceUid);
  EXPECT_EQ(object.frameOfReferenceUid, series.frameOfReferenceUid);
  EXPECT_EQ(object.studyInstanceUid, series.studyInstanceUid); // patient and study copied from the source
  EXPECT_EQ(object.patientId, series.patientId);
  EXPECT_NE(object.seriesInstanceUid, series.seriesInstanceUid);
  EXPECT_EQ(object.frameCount, 5u);
  EXPECT_EQ(object.referencedInstanceUids.size(), 8u); // every instance of the series, the frames' among them
  for (const auto& slice : series.slices)
    EXPECT_NE(std::find(object.referencedInstanceUids.begin(), object.referencedInstanceUids.end(), slice.sopInstanceUid),
              object.referencedInstanceUids.end());
  ASSERT_EQ(object.segments.size(), 1u);
  EXPECT_EQ(object.segments[0].label, "GTV");
  std::vector<std::string> warnings;
  const ImageU8 read = readSegmentationMask(object, 1, series, &warnings);
  EXPECT_TRUE(read.geometry.sameGrid(series.geometry));
  EXPECT_GT(countSet(mask), 40u);
  EXPECT_EQ(countDifferences(read, mask), 0u);
  EXPECT_TRUE(warnings.empty());
}

TEST(DicomSeg, Several_segments_are_read_one_at_a_time_and_picked_by_number_or_label) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  const ImageU8 first = ballMask(series.geometry, {4, 4, 3}, 2.2, 1, 5);
  const ImageU8 second = ballMask(series.geometry, {6, 4, 4}, 3.1, 2, 7); // overlaps the first
  DicomSegDocument document = segDocumentFor(series);
  document.segments = {segment("T1"), segment("Edema")};
  addMaskFrames(document, 1, first, series);
  addMaskFrames(document, 2, second, series);
  std::reverse(document.frames.begin(), document.frames.end());
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  ASSERT_EQ(object.segments.size(), 2u);
  EXPECT_EQ(selectSegment(object, "2"), 2);
  EXPECT_EQ(selectSegment(object, "Edema"), 2);
  EXPECT_EQ(selectSegment(object, "edema"), 2);
  EXPECT_EQ(selectSegment(object, "T1"), 1);
  EXPECT_NE(test::inputErrorOf([&] { selectSegment(object, ""); }).find("1 T1, 2 Edema"), std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { selectSegment(object, "GTV"); }).find("no segment 'GTV'"), std::string::npos);
  EXPECT_EQ(countDifferences(readSegmentationMask(object, 1, series), first), 0u);
  EXPECT_EQ(countDifferences(readSegmentationMask(object, 2, series), second), 0u);
}

TEST(DicomSeg, Fractional_values_count_as_inside_from_half_the_maximum_on) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  DicomSegDocument document = segDocumentFor(series);
  document.fractional = true;
  document.maxFractionalValue = 200;
  document.segments.push_back(segment("probability"));
  DicomSegFrame frame;
  frame.position = series.slices[3].position;
  frame.pixels.assign(11 * 9, 0);
  const std::uint8_t values[] = {0, 1, 99, 100, 101, 200};
  for (std::size_t p = 0; p < frame.pixels.size(); ++p) frame.pixels[p] = values[p % 6];
  document.frames.push_back(frame);
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  EXPECT_EQ(object.segmentationType, "FRACTIONAL");
  EXPECT_EQ(object.maxFractionalValue, 200);
  const ImageU8 read = readSegmentationMask(object, 1, series);
  for (std::size_t p = 0; p < frame.pixels.size(); ++p)
    EXPECT_EQ(read.at(p % 11, p / 11, 3), values[p % 6] >= 100 ? 1 : 0) << "pixel " << p;
  EXPECT_EQ(countSet(read), 48u); // 16 full cycles of six values, three of them inside; the last 3 pixels are 0, 1, 99
}

TEST(DicomSeg, An_oblique_series_round_trips_through_a_SEG) {
  TempFolder folder;
  const Geometry g = test::makeGeometry(10, 12, 6, {1.1, 0.9, 1.7}, {20, -14, 33},
                                        test::rotation(25.0, glm::normalize(glm::dvec3(1, 2, 0.5))));
  const DicomSeries series = writeSeries(folder / "series", g);
  EXPECT_LT(std::abs(series.geometry.direction[2].z), 0.99); // really oblique
  const ImageU8 mask = ballMask(series.geometry, {5, 6, 3}, 2.5, 1, 4);
  DicomSegDocument document = segDocumentFor(series);
  document.segments.push_back(segment("GTV"));
  addMaskFrames(document, 1, mask, series);
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  EXPECT_EQ(countDifferences(readSegmentationMask(object, 1, series), mask), 0u);
  // The same with the orientation in every frame's functional group instead of the shared one.
  document.perFrameOrientation = true;
  const SegmentationObject perFrame = writeAndInspect(document, folder / "per-frame.dcm");
  std::vector<std::string> warnings;
  EXPECT_EQ(countDifferences(readSegmentationMask(perFrame, 1, series, &warnings), mask), 0u);
  EXPECT_TRUE(warnings.empty());
}

TEST(DicomSeg, Frames_on_a_finer_in_plane_grid_are_resampled_with_nearest_neighbour_and_a_warning) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  const Geometry& g = series.geometry;
  DicomSegDocument document = segDocumentFor(series);
  document.rows = 18;
  document.columns = 22;
  document.pixelSpacing = glm::dvec2(g.spacing.x / 2, g.spacing.y / 2);
  document.segments.push_back(segment("GTV"));
  DicomSegFrame frame;
  frame.position = series.slices[2].position; // same first pixel: reference voxel (i, j) is frame pixel (2i, 2j)
  frame.pixels.assign(18 * 22, 0);
  for (int v = 0; v < 18; ++v)
    for (int u = 0; u < 22; ++u) frame.pixels[std::size_t(v * 22 + u)] = (u * 7 + v * 3) % 5 == 0;
  document.frames.push_back(frame);
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  std::vector<std::string> warnings;
  const ImageU8 read = readSegmentationMask(object, 1, series, &warnings);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("nearest neighbour"), std::string::npos);
  for (std::size_t j = 0; j < g.size[1]; ++j)
    for (std::size_t i = 0; i < g.size[0]; ++i)
      EXPECT_EQ(read.at(i, j, 2), (i * 2 * 7 + j * 2 * 3) % 5 == 0 ? 1 : 0) << i << "," << j;
  for (std::size_t k = 0; k < g.size[2]; ++k) {
    if (k == 2) continue;
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i) EXPECT_EQ(read.at(i, j, k), 0);
  }
}

TEST(DicomSeg, A_SEG_on_thicker_slices_fills_the_slices_it_covers_by_nearest_neighbour_along_the_normal) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", test::makeGeometry(11, 9, 12, {1.0, 1.25, 1.0}, {-5, 3, 10}));
  DicomSegDocument document = segDocumentFor(series);
  document.sliceThickness = 3.0; // the SEG's slices are 3 mm apart: on reference slices 0, 3, 6, 9
  document.segments.push_back(segment("GTV"));
  for (const int k : {6, 3}) { // sparse: only two of its slices hold the segment
    DicomSegFrame frame;
    frame.position = series.slices[std::size_t(k)].position;
    frame.pixels.assign(11 * 9, 0);
    for (std::size_t p = 0; p < frame.pixels.size(); ++p) frame.pixels[p] = (p % std::size_t(k)) == 0;
    document.frames.push_back(frame);
  }
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  std::vector<std::string> warnings;
  const ImageU8 read = readSegmentationMask(object, 1, series, &warnings);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("along the slice normal"), std::string::npos) << warnings[0];
  // Reference slice k takes the SEG slice nearest to it within 1.5 mm: 2-4 from 3, 5-7 from 6.
  for (std::size_t k = 0; k < 12; ++k) {
    const int source = k >= 2 && k <= 4 ? 3 : k >= 5 && k <= 7 ? 6 : 0;
    for (std::size_t p = 0; p < 11 * 9; ++p)
      EXPECT_EQ(read.at(p % 11, p / 11, k), source && p % std::size_t(source) == 0 ? 1 : 0) << "slice " << k << " pixel " << p;
  }
}

TEST(DicomSeg, A_SEG_of_another_series_is_refused_naming_both_series) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  const DicomSeries other = writeSeries(folder / "other", smallGeometry(), "another-series");
  DicomSegDocument document = segDocumentFor(other);
  document.segments.push_back(segment("GTV"));
  addMaskFrames(document, 1, ballMask(other.geometry, {5, 4, 4}, 2, 3, 4), other);
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  const std::string message = test::inputErrorOf([&] { readSegmentationMask(object, 1, series); });
  EXPECT_NE(message.find(folder / "seg.dcm"), std::string::npos) << message;
  EXPECT_NE(message.find("references series " + other.seriesInstanceUid), std::string::npos) << message;
  EXPECT_NE(message.find(series.seriesInstanceUid), std::string::npos) << message;
}

TEST(DicomSeg, An_empty_segment_is_refused) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  DicomSegDocument document = segDocumentFor(series);
  document.segments = {segment("GTV"), segment("nothing"), segment("zeros")};
  addMaskFrames(document, 1, ballMask(series.geometry, {5, 4, 4}, 2, 3, 4), series);
  DicomSegFrame zeros;
  zeros.segment = 3;
  zeros.position = series.slices[1].position;
  zeros.pixels.assign(11 * 9, 0);
  document.frames.push_back(zeros);
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  EXPECT_NE(test::inputErrorOf([&] { readSegmentationMask(object, 2, series); }).find("segment 2 (nothing) is empty"),
            std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { readSegmentationMask(object, 3, series); }).find("segment 3 (zeros) is empty"),
            std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { readSegmentationMask(object, 4, series); }).find("has no segment 4"), std::string::npos);
}

TEST(DicomSeg, Frames_beyond_the_slices_or_beside_the_grid_are_refused_as_off_the_grid) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  const glm::dvec3 normal = series.geometry.direction[2];
  auto writeWithFrameAt = [&](const glm::dvec3& position, const std::string& name) {
    DicomSegDocument document = segDocumentFor(series);
    document.segments.push_back(segment("GTV"));
    addMaskFrames(document, 1, ballMask(series.geometry, {5, 4, 4}, 2.5, 3, 5), series);
    document.frames[1].position = position;
    return writeAndInspect(document, folder / name);
  };
  // 0.6 of the 2 mm slice spacing beyond the last slice: more than half a spacing from every slice.
  const SegmentationObject beyond = writeWithFrameAt(series.slices.back().position + normal * 1.2, "beyond.dcm");
  const std::string message = test::inputErrorOf([&] { readSegmentationMask(beyond, 1, series); });
  EXPECT_EQ(message.rfind(folder / "beyond.dcm: frame 2", 0), 0u) << message;
  EXPECT_NE(message.find("lies off the reference slices"), std::string::npos) << message;
  const SegmentationObject below = writeWithFrameAt(series.slices.front().position - normal * 20.0, "below.dcm");
  EXPECT_NE(test::inputErrorOf([&] { readSegmentationMask(below, 1, series); }).find("lies off the reference slices"),
            std::string::npos);
  const SegmentationObject aside =
      writeWithFrameAt(series.slices[4].position + series.geometry.direction[0] * 40.0, "aside.dcm");
  EXPECT_NE(test::inputErrorOf([&] { readSegmentationMask(aside, 1, series); }).find("outside the reference grid"),
            std::string::npos);
}

TEST(DicomSeg, A_frame_between_two_slices_goes_to_the_nearer_one_with_a_warning) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  DicomSegDocument document = segDocumentFor(series);
  document.segments.push_back(segment("GTV"));
  DicomSegFrame frame;
  frame.position = series.slices[5].position - series.geometry.direction[2] * 0.7; // 0.35 of a spacing below slice 5
  frame.pixels.assign(11 * 9, 1);
  document.frames.push_back(frame);
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  std::vector<std::string> warnings;
  const ImageU8 read = readSegmentationMask(object, 1, series, &warnings);
  EXPECT_EQ(countSet(read), 99u);
  EXPECT_EQ(read.at(3, 3, 5), 1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("0.7 mm"), std::string::npos) << warnings[0];
}

TEST(DicomSeg, A_truncated_SEG_is_an_input_error_naming_the_file) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", test::makeGeometry(64, 64, 4));
  DicomSegDocument document = segDocumentFor(series);
  document.segments.push_back(segment("GTV"));
  addMaskFrames(document, 1, ballMask(series.geometry, {30, 30, 2}, 20, 0, 3), series);
  writeDicomSeg(document, folder / "seg.dcm");
  const auto size = fs::file_size(folder / "seg.dcm");
  for (const double keep : {0.95, 0.6}) {
    fs::copy_file(folder / "seg.dcm", folder / "cut.dcm", fs::copy_options::overwrite_existing);
    fs::resize_file(folder / "cut.dcm", std::uintmax_t(double(size) * keep));
    const std::string message = test::inputErrorOf([&] { inspectSegmentation(folder / "cut.dcm"); });
    EXPECT_EQ(message.rfind(folder / "cut.dcm: ", 0), 0u) << message << " keep " << keep;
    EXPECT_TRUE(message.find("truncated") != std::string::npos || message.find("corrupt") != std::string::npos) << message;
  }
}

TEST(DicomSeg, The_scanner_lists_SEG_objects_apart_from_image_series) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "study/series", smallGeometry());
  DicomSegDocument document = segDocumentFor(series);
  document.segments.push_back(segment("GTV"));
  addMaskFrames(document, 1, ballMask(series.geometry, {5, 4, 4}, 2.5, 3, 5), series);
  writeDicomSeg(document, folder / "study/seg.dcm");
  const DicomScanResult scan = scanDicom(folder / "study");
  ASSERT_EQ(scan.series.size(), 1u);
  EXPECT_EQ(scan.series[0].slices.size(), 8u);
  EXPECT_TRUE(scan.skipped.empty());
  ASSERT_EQ(scan.segmentations.size(), 1u);
  EXPECT_EQ(scan.segmentations[0].referencedSeriesUid, series.seriesInstanceUid);
  // A folder holding only a segmentation is listed too, not refused as "no DICOM image".
  fs::create_directories(folder / "only");
  fs::copy_file(folder / "study/seg.dcm", folder / "only/seg.dcm");
  EXPECT_EQ(scanDicom(folder / "only").segmentations.size(), 1u);
  // One cut short inside its headers stops the scan naming it, rather than being skipped.
  fs::resize_file(folder / "only/seg.dcm", 900);
  const std::string message = test::inputErrorOf([&] { scanDicom(folder / "only"); });
  EXPECT_EQ(message.rfind(folder / "only/seg.dcm: SEG object is corrupt or truncated", 0), 0u) << message;
}

TEST(DicomSeg, Tumor_index_export_gives_one_segment_per_mask_or_per_overlap_region) {
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  ImageU8 index(series.geometry, 0);
  const ImageU8 t1 = ballMask(series.geometry, {4, 4, 3}, 2.5, 1, 5);
  const ImageU8 pet = ballMask(series.geometry, {6, 4, 4}, 2.5, 2, 6);
  const ImageU8 t1Later = ballMask(series.geometry, {5, 5, 4}, 1.5, 3, 5);
  for (std::size_t v = 0; v < index.voxels.size(); ++v)
    index.voxels[v] = std::uint8_t(t1.voxels[v] | (pet.voxels[v] << 2) | (t1Later.voxels[v] << 3));
  const DicomSegDocument masks = tumorIndexSegDocument(index, "index.nii.gz", series, 1, false);
  ASSERT_EQ(masks.segments.size(), 2u); // no T2 voxel: no T2 segment
  EXPECT_EQ(masks.segments[0].label, "T1");
  EXPECT_EQ(masks.segments[1].label, "PET");
  EXPECT_EQ(masks.segments[1].rgb, glm::dvec3(0, 0, 1));
  const SegmentationObject object = writeAndInspect(masks, folder / "masks.dcm");
  EXPECT_EQ(countDifferences(readSegmentationMask(object, 1, series), t1), 0u);
  EXPECT_EQ(countDifferences(readSegmentationMask(object, 2, series), pet), 0u);

  const DicomSegDocument regions = tumorIndexSegDocument(index, "index.nii.gz", series, 1, true);
  ASSERT_EQ(regions.segments.size(), 3u);
  EXPECT_EQ(regions.segments[0].label, "T1");
  EXPECT_EQ(regions.segments[1].label, "PET");
  EXPECT_EQ(regions.segments[2].label, "T1+PET");
  EXPECT_EQ(regions.segments[2].rgb, glm::dvec3(1, 0, 1));
  const SegmentationObject regionObject = writeAndInspect(regions, folder / "regions.dcm");
  ImageU8 both(series.geometry, 0);
  for (std::size_t v = 0; v < both.voxels.size(); ++v) both.voxels[v] = t1.voxels[v] & pet.voxels[v];
  EXPECT_GT(countSet(both), 0u);
  EXPECT_EQ(countDifferences(readSegmentationMask(regionObject, 3, series), both), 0u);

  const DicomSegDocument later = tumorIndexSegDocument(index, "index.nii.gz", series, 2, false);
  ASSERT_EQ(later.segments.size(), 1u);
  EXPECT_EQ(countDifferences(readSegmentationMask(writeAndInspect(later, folder / "later.dcm"), 1, series), t1Later), 0u);

  ImageU8 shifted = index;
  shifted.geometry.origin.x += 0.5;
  EXPECT_NE(test::inputErrorOf([&] { tumorIndexSegDocument(shifted, "index.nii.gz", series, 1, false); }).find("index.nii.gz"),
            std::string::npos);
}

TEST(DicomSeg, Pydicom_liver_SEG_files_are_listed_as_their_tags_say) {
  for (const char* name : {"liver_1frame.dcm", "liver_expb_1frame.dcm"}) {
    SCOPED_TRACE(name);
    const auto object = inspectSegmentation(kPydicomFiles + name);
    ASSERT_TRUE(object.has_value());
    EXPECT_EQ(object->kind, "SEG");
    EXPECT_EQ(object->segmentationType, "BINARY");
    EXPECT_EQ(object->rows, 512);
    EXPECT_EQ(object->columns, 512);
    EXPECT_EQ(object->referencedSeriesUid, "1.2.392.200103.20080913.113635.1.2009.6.22.21.43.10.23430.1");
    EXPECT_EQ(object->frameOfReferenceUid, "1.2.392.200103.20080913.113635.3.2009.6.22.21.44.34.23882.1");
    EXPECT_EQ(object->patientId, "99000");
    ASSERT_EQ(object->segments.size(), 1u);
    EXPECT_EQ(object->segments[0].number, 1);
    EXPECT_EQ(object->segments[0].label, "Liver");
    EXPECT_EQ(object->segments[0].algorithmType, "SEMIAUTOMATIC");
    EXPECT_EQ(object->referencedInstanceUids.size(), 3u);
    EXPECT_EQ(object->referencedInstanceUids[0], "1.2.392.200103.20080913.113635.2.2009.6.22.21.43.10.23433.1");
  }
}

TEST(DicomSeg, A_SEG_that_DCMTK_cannot_read_is_refused_and_frees_what_the_reader_made) {
  // Without PixelData DCMTK's DcmSegmentation::read fails after it built the modules; its own
  // loadDataset would lose that object (LeakSanitizer fails this test in the sanitized build
  // if the reader's object is not freed on that path).
  TempFolder folder;
  const DicomSeries series = writeSeries(folder / "series", smallGeometry());
  DicomSegDocument document = segDocumentFor(series);
  document.segments.push_back(segment("GTV"));
  addMaskFrames(document, 1, ballMask(series.geometry, {5, 4, 4}, 2, 3, 4), series);
  const SegmentationObject object = writeAndInspect(document, folder / "seg.dcm");
  DcmFileFormat file;
  ASSERT_TRUE(file.loadFile((folder / "seg.dcm").c_str()).good());
  delete file.getDataset()->remove(DCM_PixelData);
  ASSERT_TRUE(file.saveFile((folder / "seg.dcm").c_str(), EXS_LittleEndianExplicit).good());
  const std::string message = test::inputErrorOf([&] { readSegmentationMask(object, 1, series); });
  EXPECT_EQ(message.rfind(folder / "seg.dcm: ", 0), 0u) << message;
  EXPECT_NE(message.find("cannot read the DICOM SEG"), std::string::npos) << message;
}

TEST(DicomSeg, Pydicom_liver_SEG_cut_to_one_frame_of_three_is_refused_on_its_series_without_a_crash) {
  // liver_1frame.dcm describes three frames (per-frame groups at z -128.69, -127.69, -126.69) but
  // holds the pixels of one: reading it onto a series built to its geometry must end in one line.
  const auto object = inspectSegmentation(kPydicomFiles + "liver_1frame.dcm");
  ASSERT_TRUE(object.has_value());
  TempFolder folder;
  DicomWriteOptions options;
  options.seriesInstanceUid = object->referencedSeriesUid;
  options.frameOfReferenceUid = object->frameOfReferenceUid;
  const Geometry g = test::makeGeometry(512, 512, 3, {0.810547, 0.810547, 1.0}, {-235.2, -226.8, -128.69});
  writeDicomSeries(test::makeVolume(g, [](std::size_t, std::size_t, std::size_t) { return 0.f; }), folder / "series", options);
  const DicomSeries series = scanDicom(folder / "series").series.front();
  const std::string message = test::inputErrorOf([&] { readSegmentationMask(*object, 1, series); });
  EXPECT_EQ(message.rfind(kPydicomFiles + "liver_1frame.dcm: ", 0), 0u) << message;
  EXPECT_NE(message.find("NumberOfFrames"), std::string::npos) << message;
}
