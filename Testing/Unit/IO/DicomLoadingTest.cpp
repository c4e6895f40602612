// Loading DICOM series: ordering, geometry, pixel formats and the warnings a clinician
// must see. Every input is written here with known geometry and voxel values.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/DicomVolumeReader.h"
#include "IO/NiftiIO.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

namespace fs = std::filesystem;
using namespace tv;
using tv::test::TempFolder;

namespace {

void expectGeometryNear(const Geometry& a, const Geometry& b, double tolerance) {
  EXPECT_EQ(a.size, b.size);
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(a.origin[r], b.origin[r], tolerance) << "origin " << r;
    EXPECT_NEAR(a.spacing[r], b.spacing[r], tolerance) << "spacing " << r;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.direction[c][r], b.direction[c][r], tolerance) << "direction " << r << c;
  }
}

ImageF rampVolume(const Geometry& g) {
  return test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i + 10 * j + 100 * k); });
}

DicomSeries onlySeries(const std::string& folder) {
  DicomScanResult scan = scanDicom(folder);
  EXPECT_EQ(scan.series.size(), 1u);
  return scan.series.at(0);
}

bool hasWarning(const DicomSeries& s, const std::string& text) {
  return std::any_of(s.warnings.begin(), s.warnings.end(), [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

} // namespace

TEST(DicomLoading, Ch2_written_as_DICOM_and_read_back_keeps_the_ch2_geometry_and_voxels) {
  const ImageF ch2 = readNiftiFloat(TUMORVIS_CH2_PATH);
  // The header of ch2.nii.gz: 181x217x181, 1 mm, sform RAS origin (-90, -125, -71) and
  // identity axes; in LPS that is origin (90, 125, -71) and axes diag(-1, -1, 1).
  ASSERT_EQ(ch2.geometry.size, (std::array<std::size_t, 3>{181, 217, 181}));
  expectGeometryNear(ch2.geometry,
                     test::makeGeometry(181, 217, 181, glm::dvec3(1.0), glm::dvec3(90, 125, -71),
                                        glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1))),
                     1e-6);
  TempFolder folder;
  writeDicomSeries(ch2, folder.path(), DicomWriteOptions{});
  const DicomSeries series = onlySeries(folder.path());
  EXPECT_TRUE(series.warnings.empty());
  const ImageF back = readDicomVolume(series);
  expectGeometryNear(back.geometry, ch2.geometry, 1e-4);
  EXPECT_EQ(back.voxels, ch2.voxels);
}

TEST(DicomLoading, Shuffled_file_names_give_an_identical_volume) {
  const Geometry g = test::makeGeometry(6, 5, 12, {0.8, 0.8, 2.5}, {-10, 20, 30});
  const ImageF image = rampVolume(g);
  TempFolder ordered, shuffled;
  writeDicomSeries(image, ordered.path(), DicomWriteOptions{});
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(ordered.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<std::size_t> order(files.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937 engine(7);
  std::shuffle(order.begin(), order.end(), engine);
  // New names sort in the shuffled order; InstanceNumber stays as written.
  for (std::size_t i = 0; i < files.size(); ++i)
    fs::copy_file(files[order[i]], shuffled / ("x" + std::to_string(1000 + i)));
  const ImageF a = readDicomVolume(onlySeries(ordered.path()));
  const ImageF b = readDicomVolume(onlySeries(shuffled.path()));
  EXPECT_EQ(a.voxels, b.voxels);
  EXPECT_EQ(a.voxels, image.voxels);
  expectGeometryNear(a.geometry, b.geometry, 0.0);
}

TEST(DicomLoading, Slices_are_ordered_by_position_not_by_instance_number) {
  const Geometry g = test::makeGeometry(4, 4, 6);
  const ImageF image = rampVolume(g);
  TempFolder folder;
  DicomWriteOptions o;
  // InstanceNumber counts down while positions go up.
  o.extraAttributes = [&](DcmItem& ds, int slice) {
    ds.putAndInsertString(DCM_InstanceNumber, std::to_string(100 - slice).c_str());
  };
  writeDicomSeries(image, folder.path(), o);
  EXPECT_EQ(readDicomVolume(onlySeries(folder.path())).voxels, image.voxels);
}

TEST(DicomLoading, A_removed_middle_slice_gives_a_gap_warning_and_no_interpolation) {
  const Geometry g = test::makeGeometry(4, 4, 9, {1, 1, 3});
  TempFolder folder;
  writeDicomSeries(rampVolume(g), folder.path(), DicomWriteOptions{});
  fs::remove(folder / "IM0005.dcm");
  const DicomSeries s = onlySeries(folder.path());
  EXPECT_EQ(s.slices.size(), 8u);
  EXPECT_TRUE(hasWarning(s, "gap of 6 mm")) << (s.warnings.empty() ? "" : s.warnings[0]);
  EXPECT_DOUBLE_EQ(s.geometry.spacing.z, 3.0);
}

TEST(DicomLoading, Duplicate_positions_and_uneven_spacing_are_reported) {
  TempFolder folder;
  const Geometry g = test::makeGeometry(3, 3, 5, {1, 1, 2});
  writeDicomSeries(rampVolume(g), folder.path(), DicomWriteOptions{});
  fs::copy_file(folder / "IM0003.dcm", folder / "IM0003-copy.dcm");
  DicomSeries dup = onlySeries(folder.path());
  EXPECT_TRUE(hasWarning(dup, "duplicate slice position"));
  EXPECT_EQ(dup.slices.size(), 5u);

  TempFolder uneven;
  DicomWriteOptions o;
  o.extraAttributes = [](DcmItem& ds, int slice) {
    const double z = slice * 2.0 + (slice == 3 ? 0.4 : 0.0);
    ds.putAndInsertString(DCM_ImagePositionPatient, ("0\\0\\" + std::to_string(z)).c_str());
  };
  writeDicomSeries(rampVolume(g), uneven.path(), o);
  EXPECT_TRUE(hasWarning(onlySeries(uneven.path()), "uneven slice spacing"));
}

TEST(DicomLoading, Per_slice_rescale_slope_and_intercept_are_applied) {
  const Geometry g = test::makeGeometry(8, 8, 4);
  // Each slice spans its own range, with fractions: one slope could not hold them all well.
  const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    return float((i + 8 * j) * 0.37 * std::pow(10.0, double(k)) - 5.0);
  });
  TempFolder folder;
  DicomWriteOptions o;
  o.rescale = DicomWriteOptions::Rescale::PerSlice;
  writeDicomSeries(image, folder.path(), o);
  const DicomSeries s = onlySeries(folder.path());
  EXPECT_NE(s.slices[0].rescaleSlope, s.slices[3].rescaleSlope);
  const ImageF back = readDicomVolume(s);
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t n = 0; n < 64; ++n) {
      const std::size_t idx = k * 64 + n;
      // Quantisation error is at most half a stored step of that slice.
      EXPECT_NEAR(back.voxels[idx], image.voxels[idx], 0.5 * s.slices[k].rescaleSlope * 1.0001 + 1e-3) << idx;
    }
}

TEST(DicomLoading, Signed_16_bit_values_are_read_with_their_sign) {
  const Geometry g = test::makeGeometry(10, 10, 3);
  const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    return float(int(i * 700 + j * 300 + k) - 4000);
  });
  TempFolder folder;
  writeDicomSeries(image, folder.path(), DicomWriteOptions{});
  const DicomSeries s = onlySeries(folder.path());
  EXPECT_EQ(s.pixelType(), "int16");
  const ImageF back = readDicomVolume(s);
  EXPECT_EQ(back.voxels, image.voxels);
  EXPECT_EQ(*std::min_element(back.voxels.begin(), back.voxels.end()), -4000.0f);
}

TEST(DicomLoading, Unsigned_8_bit_and_unsigned_16_bit_are_read) {
  const Geometry g = test::makeGeometry(5, 5, 2);
  for (int bits : {8, 16}) {
    const ImageF image = test::makeVolume(g, [&](std::size_t i, std::size_t j, std::size_t k) {
      return float(bits == 8 ? (i * 50 + j + k) : (i * 13000 + j + k));
    });
    TempFolder folder;
    DicomWriteOptions o;
    o.bitsAllocated = bits;
    o.signedPixels = false;
    writeDicomSeries(image, folder.path(), o);
    const DicomSeries s = onlySeries(folder.path());
    EXPECT_EQ(s.pixelType(), bits == 8 ? "uint8" : "uint16");
    EXPECT_EQ(readDicomVolume(s).voxels, image.voxels) << bits;
  }
}

TEST(DicomLoading, Big_endian_implicit_RLE_and_JPEG_lossless_files_decode_to_the_same_volume) {
  const Geometry g = test::makeGeometry(16, 12, 3);
  const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    return float(int(i * 37 + j * 91 + k * 5) % 2000 - 300);
  });
  using E = DicomWriteOptions::Encoding;
  for (E encoding : {E::BigEndianExplicit, E::LittleEndianImplicit, E::RleLossless, E::JpegLossless}) {
    TempFolder folder;
    DicomWriteOptions o;
    o.encoding = encoding;
    writeDicomSeries(image, folder.path(), o);
    EXPECT_EQ(readDicomVolume(onlySeries(folder.path())).voxels, image.voxels) << int(encoding);
  }
}

TEST(DicomLoading, A_multi_frame_file_with_per_frame_positions_reads_like_single_frames) {
  const Geometry g = test::makeGeometry(7, 6, 5, {0.5, 0.5, 1.5}, {1, 2, 3}, test::rotation(20, {1, 1, 0}));
  const ImageF image = rampVolume(g);
  TempFolder folder;
  DicomWriteOptions o;
  o.multiFrame = true;
  o.sopClassUid = "1.2.840.10008.5.1.4.1.1.4.1"; // Enhanced MR
  writeDicomSeries(image, folder.path(), o);
  const DicomSeries s = onlySeries(folder.path());
  EXPECT_EQ(s.slices.size(), 5u);
  const ImageF back = readDicomVolume(s);
  expectGeometryNear(back.geometry, g, 1e-5);
  EXPECT_EQ(back.voxels, image.voxels);
}

TEST(DicomLoading, Two_series_mixed_in_one_folder_come_out_as_two) {
  TempFolder folder;
  DicomWriteOptions a, b;
  a.uidSeed = "series-a";
  a.fileNamePrefix = "A";
  b.uidSeed = "series-b";
  b.fileNamePrefix = "B";
  b.seriesNumber = 2;
  writeDicomSeries(rampVolume(test::makeGeometry(4, 4, 3)), folder.path(), a);
  writeDicomSeries(rampVolume(test::makeGeometry(6, 5, 7, {1, 1, 1}, {0, 0, 0.5})), folder.path(), b);
  const DicomScanResult scan = scanDicom(folder.path());
  ASSERT_EQ(scan.series.size(), 2u);
  EXPECT_EQ(scan.series[0].geometry.size, (std::array<std::size_t, 3>{4, 4, 3}));
  EXPECT_EQ(scan.series[1].geometry.size, (std::array<std::size_t, 3>{6, 5, 7}));
  EXPECT_NE(scan.series[0].uid, scan.series[1].uid);
}

TEST(DicomLoading, One_series_uid_with_two_orientations_is_split_into_two_parts) {
  TempFolder folder;
  DicomWriteOptions a, b;
  a.seriesInstanceUid = b.seriesInstanceUid = "1.2.3.4.5";
  a.fileNamePrefix = "A";
  b.fileNamePrefix = "B";
  b.uidSeed = "other-instances";
  writeDicomSeries(rampVolume(test::makeGeometry(4, 4, 3)), folder.path(), a);
  writeDicomSeries(rampVolume(test::makeGeometry(4, 4, 3, glm::dvec3(1), glm::dvec3(0), test::rotation(90, {1, 0, 0}))),
                   folder.path(), b);
  const DicomScanResult scan = scanDicom(folder.path());
  ASSERT_EQ(scan.series.size(), 2u);
  EXPECT_EQ(scan.series[0].uid, "1.2.3.4.5#1");
  EXPECT_EQ(scan.series[1].uid, "1.2.3.4.5#2");
  EXPECT_TRUE(hasWarning(scan.series[0], "split into 2 parts"));
}

TEST(DicomLoading, An_oblique_series_keeps_its_direction) {
  const glm::dmat3 oblique = test::rotation(25, {0.3, -0.5, 0.8});
  const Geometry g = test::makeGeometry(9, 7, 6, {0.9, 1.1, 2.0}, {-40, 15, 60}, oblique);
  const ImageF image = rampVolume(g);
  TempFolder folder;
  writeDicomSeries(image, folder.path(), DicomWriteOptions{});
  const ImageF back = readDicomVolume(onlySeries(folder.path()));
  expectGeometryNear(back.geometry, g, 1e-5);
  EXPECT_EQ(back.voxels, image.voxels);
  // The far corner lands where the oblique axes put it.
  const glm::dvec3 corner = back.geometry.indexToWorld(glm::dvec3(8, 6, 5));
  const glm::dvec3 expected = glm::dvec3(-40, 15, 60) + oblique * glm::dvec3(8 * 0.9, 6 * 1.1, 5 * 2.0);
  EXPECT_NEAR(glm::length(corner - expected), 0.0, 1e-4);
}

TEST(DicomLoading, A_left_handed_stack_is_read_in_spatial_order) {
  // Slices written along -normal (k axis opposite to row x column): positions decide the
  // order, the voxel at the lowest position along the normal comes first.
  const glm::dmat3 leftHanded(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1));
  const Geometry g = test::makeGeometry(3, 3, 4, glm::dvec3(1), glm::dvec3(0, 0, 10), leftHanded);
  const ImageF image = rampVolume(g);
  TempFolder folder;
  writeDicomSeries(image, folder.path(), DicomWriteOptions{});
  const ImageF back = readDicomVolume(onlySeries(folder.path()));
  EXPECT_NEAR(back.geometry.origin.z, 7.0, 1e-9);
  EXPECT_NEAR(back.geometry.direction[2].z, 1.0, 1e-9);
  // Same physical voxel at the same world point.
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(back.at(1, 2, k), image.at(1, 2, 3 - k));
}
