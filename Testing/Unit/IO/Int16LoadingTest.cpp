// The int16 path of `tumorvis convert` (no float volume) and the parallel header scan: the
// same voxels, the same NIfTI file, the same first error as the float and sequential paths.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/DicomVolumeReader.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>

using namespace tv;
using tv::test::TempFolder;

namespace {

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// -6000 .. 4288 over 12 x 10 x 6 voxels of 0.8 x 0.8 x 2.5 mm.
ImageF signedRamp() {
  const Geometry g = test::makeGeometry(12, 10, 6, {0.8, 0.8, 2.5}, {-40, 12, 7});
  return test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(int(i * 900 + j * 37 + k * 5) - 6000); });
}

} // namespace

TEST(Int16Loading, Signed_series_read_as_int16_hold_the_written_values_and_write_the_same_NIfTI_file) {
  const ImageF image = signedRamp();
  TempFolder folder;
  writeDicomSeries(image, folder.path(), DicomWriteOptions{});
  const VolumeListing listing = describeVolumes(folder.path());
  const std::optional<ImageS16> compact = loadVolumeInt16(listing, "");
  ASSERT_TRUE(compact.has_value());
  ASSERT_EQ(compact->voxels.size(), image.voxels.size());
  for (std::size_t n = 0; n < image.voxels.size(); ++n) ASSERT_EQ(float(compact->voxels[n]), image.voxels[n]) << n;
  // The float path's compact storage and the int16 path write one and the same file.
  writeNifti(loadVolume(listing, ""), folder / "float.nii", NiftiWriteOptions{true});
  writeNifti(*compact, folder / "int16.nii");
  const std::string a = bytesOf(folder / "float.nii"), b = bytesOf(folder / "int16.nii");
  EXPECT_GT(a.size(), 352u + 2 * image.voxels.size() - 1);
  EXPECT_TRUE(a == b) << "header or voxels differ";
}

TEST(Int16Loading, Fractional_or_out_of_range_values_are_declined_for_the_float_reader) {
  const Geometry g = test::makeGeometry(8, 8, 3);
  {
    const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i + 8 * j) * 0.37f + float(k); });
    TempFolder folder;
    DicomWriteOptions o;
    o.rescale = DicomWriteOptions::Rescale::PerSlice;
    writeDicomSeries(image, folder.path(), o);
    EXPECT_FALSE(readDicomVolumeInt16(scanDicom(folder.path()).series.at(0)).has_value()) << "fractions";
  }
  {
    const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i * 8000 + j + k); }); // up to 56009
    TempFolder folder;
    DicomWriteOptions o;
    o.signedPixels = false;
    writeDicomSeries(image, folder.path(), o);
    const DicomSeries s = scanDicom(folder.path()).series.at(0);
    EXPECT_FALSE(readDicomVolumeInt16(s).has_value()) << "uint16 beyond 32767";
    EXPECT_EQ(readDicomVolume(s).voxels, image.voxels);
  }
}

TEST(Int16Loading, Of_several_bad_files_the_scan_reports_the_first_in_name_order) {
  const Geometry g = test::makeGeometry(6, 6, 70); // three chunks of the parallel scan
  TempFolder folder;
  writeDicomSeries(test::makeVolume(g, [](std::size_t, std::size_t, std::size_t k) { return float(k); }), folder.path(), DicomWriteOptions{});
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(folder.path())) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 70u);
  for (std::size_t n : {std::size_t(65), std::size_t(40), std::size_t(41)}) {
    DcmFileFormat file;
    ASSERT_TRUE(file.loadFile(files[n].c_str()).good());
    file.getDataset()->putAndInsertString(DCM_ImageOrientationPatient, "1\\0\\0\\1\\0\\0"); // row = column
    ASSERT_TRUE(file.saveFile(files[n].c_str()).good());
  }
  try {
    scanDicom(folder.path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(files[40]), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ImageOrientationPatient"), std::string::npos) << e.what();
  }
}

namespace {

/// Sets RescaleSlope 1 and RescaleIntercept `intercept` in every file of `folder`.
void setRescale(const std::string& folder, const char* intercept) {
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    DcmFileFormat file;
    ASSERT_TRUE(file.loadFile(e.path().c_str()).good());
    file.getDataset()->putAndInsertString(DCM_RescaleSlope, "1");
    file.getDataset()->putAndInsertString(DCM_RescaleIntercept, intercept);
    ASSERT_TRUE(file.saveFile(e.path().c_str()).good());
  }
}

} // namespace

TEST(Int16Loading, A_voxel_buffer_of_a_series_with_a_whole_intercept_holds_the_stored_values_plus_the_intercept_and_writes_the_same_file) {
  const ImageF image = signedRamp();
  TempFolder folder;
  writeDicomSeries(image, folder.path(), DicomWriteOptions{});
  setRescale(folder.path(), "-1024");
  const VolumeListing listing = describeVolumes(folder.path());
  const std::optional<VoxelBuffer<std::int16_t>> buffer = loadVoxelsInt16(listing, "");
  ASSERT_TRUE(buffer.has_value());
  ASSERT_EQ(buffer->size(), image.voxels.size());
  for (std::size_t n = 0; n < image.voxels.size(); ++n) ASSERT_EQ(float(buffer->data()[n]), image.voxels[n] - 1024.0f) << n;
  // The float reader (the general rescale) and its compact storage write the same file.
  writeNifti(loadVolume(listing, ""), folder / "float.nii", NiftiWriteOptions{true});
  writeNifti(*buffer, folder / "buffer.nii");
  EXPECT_TRUE(bytesOf(folder / "float.nii") == bytesOf(folder / "buffer.nii")) << "header or voxels differ";
}

TEST(Int16Loading, A_voxel_buffer_is_declined_when_the_intercept_or_unsigned_values_leave_int16s_range) {
  const Geometry g = test::makeGeometry(8, 8, 3);
  {
    const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i * 500 + j + k); }); // up to 3509
    TempFolder folder;
    writeDicomSeries(image, folder.path(), DicomWriteOptions{});
    setRescale(folder.path(), "30000"); // 30000 .. 33509: beyond 32767
    const DicomSeries s = scanDicom(folder.path()).series.at(0);
    EXPECT_FALSE(readDicomVoxelsInt16(s).has_value()) << "intercept beyond int16";
    const ImageF asFloat = readDicomVolume(s);
    for (std::size_t n = 0; n < image.voxels.size(); ++n) ASSERT_EQ(asFloat.voxels[n], image.voxels[n] + 30000.0f) << n;
  }
  {
    const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i * 8000 + j + k); }); // up to 56009
    TempFolder folder;
    DicomWriteOptions o;
    o.signedPixels = false;
    writeDicomSeries(image, folder.path(), o);
    EXPECT_FALSE(readDicomVoxelsInt16(scanDicom(folder.path()).series.at(0)).has_value()) << "uint16 beyond 32767";
  }
}

TEST(Int16Loading, A_voxel_buffer_starts_zeroed_on_a_huge_page_boundary_and_moves_without_copying) {
  const Geometry g = test::makeGeometry(256, 256, 40); // 5 MiB of int16
  VoxelBuffer<std::int16_t> buffer(g);
  ASSERT_EQ(buffer.size(), std::size_t(256 * 256 * 40));
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(buffer.data()) % (std::uintptr_t(2) << 20), 0u);
  EXPECT_TRUE(std::all_of(buffer.data(), buffer.data() + buffer.size(), [](std::int16_t v) { return v == 0; }));
  buffer.data()[buffer.size() - 1] = 7;
  const std::int16_t* where = buffer.data();
  VoxelBuffer<std::int16_t> moved(std::move(buffer));
  EXPECT_EQ(moved.data(), where);
  EXPECT_EQ(moved.data()[moved.size() - 1], 7);
}
