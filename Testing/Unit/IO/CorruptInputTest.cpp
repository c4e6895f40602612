// Corrupt geometry, truncated data and inconsistent headers (issue 14, defects 3, 5, 6, 7):
// each refused at the IO boundary with one line naming the file and the field, before ITK
// sees a matrix it would abort on and before anything is allocated for it.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "IO/DicomAttributes.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/DicomVolumeReader.h"
#include "IO/NiftiIO.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <gtest/gtest.h>
#include <nifti1.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

namespace fs = std::filesystem;
using namespace tv;
using tv::test::inputErrorOf;
using tv::test::TempFolder;

namespace {

void expectRefused(const std::string& message, const std::string& file, const std::string& field) {
  EXPECT_NE(message.find(file), std::string::npos) << "'" << message << "' does not name " << file;
  EXPECT_NE(message.find(field), std::string::npos) << "'" << message << "' does not name " << field;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// ---- NIfTI: an uncompressed file from our writer, then header bytes patched in place.

/// 8 x 8 x 8 uint8 voxels, value 1 inside, as a .nii of 352 + 512 bytes.
std::string writeSmallNifti(const TempFolder& folder, const std::string& name = "image.nii") {
  ImageU8 image(test::makeGeometry(8, 8, 8), 1);
  writeNifti(image, folder / name);
  return folder / name;
}

template <typename T>
void patch(const std::string& path, std::size_t offset, const T& value) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(std::streamoff(offset));
  f.write(reinterpret_cast<const char*>(&value), sizeof value);
  ASSERT_TRUE(bool(f));
}

#define FIELD(name) offsetof(nifti_1_header, name)

std::string readError(const std::string& path) {
  return inputErrorOf([&] { readNiftiMask(path); });
}

} // namespace

TEST(CorruptNifti, A_file_cut_to_half_or_a_tenth_is_refused_as_truncated_not_zero_filled) {
  TempFolder folder;
  for (double fraction : {0.5, 0.1}) {
    const std::string path = writeSmallNifti(folder);
    fs::resize_file(path, std::uintmax_t(352 + 512 * fraction));
    expectRefused(readError(path), path, "truncated");
  }
}

TEST(CorruptNifti, A_compressed_file_cut_to_half_is_refused_by_its_decompressed_size) {
  TempFolder folder;
  ImageF noise(test::makeGeometry(32, 32, 32), 0.f);
  for (std::size_t n = 0; n < noise.voxels.size(); ++n) noise.voxels[n] = float((n * 2654435761u) % 1000); // compresses poorly
  const std::string path = folder / "noise.nii.gz";
  writeNifti(noise, path);
  fs::resize_file(path, fs::file_size(path) / 2);
  expectRefused(inputErrorOf([&] { readNiftiFloat(path); }), path, "truncated");
}

TEST(CorruptNifti, Vox_offset_beyond_the_file_a_wider_datatype_and_absurd_dims_are_refused) {
  TempFolder folder;
  std::string path = writeSmallNifti(folder);
  patch(path, FIELD(vox_offset), 1e9f);
  expectRefused(readError(path), path, "vox_offset");
  // Found by tv_fuzz_nifti (regressions/nifti/crash-9f9ad9...): a whole, finite 1.14e27 was
  // converted to an integer byte count, which is undefined (UBSan stopped there).
  for (const float huge : {1.14327e27f, 3.4e38f}) {
    path = writeSmallNifti(folder);
    patch(path, FIELD(vox_offset), huge);
    const std::string message = readError(path);
    expectRefused(message, path, "vox_offset");
    EXPECT_NE(message.find("from 352 to 9e15"), std::string::npos) << message;
  }

  path = writeSmallNifti(folder);
  patch(path, FIELD(datatype), std::int16_t(DT_FLOAT32));
  patch(path, FIELD(bitpix), std::int16_t(32));
  expectRefused(readError(path), path, "truncated");

  path = writeSmallNifti(folder);
  patch(path, FIELD(datatype), std::int16_t(DT_FLOAT32)); // bitpix still 8
  expectRefused(readError(path), path, "bitpix");

  path = writeSmallNifti(folder);
  patch(path, FIELD(dim) + 2 * sizeof(short), std::int16_t(32767));
  expectRefused(readError(path), path, "truncated");
}

TEST(CorruptNifti, Pixdim_zero_negative_nan_or_huge_is_refused_not_taken_as_1_mm) {
  TempFolder folder;
  for (float bad : {0.f, -1.f, std::numeric_limits<float>::quiet_NaN(), 1e30f}) {
    const std::string path = writeSmallNifti(folder);
    patch(path, FIELD(pixdim) + 2 * sizeof(float), bad);
    expectRefused(readError(path), path, "pixdim[2]");
    expectRefused(inputErrorOf([&] { readNiftiGeometry(path); }), path, "pixdim[2]");
  }
}

TEST(CorruptNifti, Non_finite_or_absurd_sform_and_qform_are_refused_before_ITK_aborts_or_spins) {
  TempFolder folder;
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  std::string path = writeSmallNifti(folder);
  patch(path, FIELD(sform_code), std::int16_t(1));
  patch(path, FIELD(srow_x), nan);
  expectRefused(readError(path), path, "srow_x[0]");

  path = writeSmallNifti(folder); // the srow_y = [1e30, 1, 0, inf]: minutes in ITK's SVD
  const float row[4] = {1e30f, 1.f, 0.f, inf};
  patch(path, FIELD(sform_code), std::int16_t(1));
  patch(path, FIELD(srow_y), row);
  expectRefused(readError(path), path, "srow_y[3]");

  path = writeSmallNifti(folder);
  const float big[4] = {1e30f, 0.f, 0.f, 0.f};
  patch(path, FIELD(sform_code), std::int16_t(1));
  patch(path, FIELD(srow_x), big);
  expectRefused(readError(path), path, "sform");

  path = writeSmallNifti(folder);
  patch(path, FIELD(qform_code), std::int16_t(1));
  patch(path, FIELD(quatern_b), nan);
  expectRefused(readError(path), path, "qform");

  path = writeSmallNifti(folder);
  patch(path, FIELD(qform_code), std::int16_t(1));
  patch(path, FIELD(qoffset_x), inf);
  expectRefused(readError(path), path, "qoffset");
}

TEST(CorruptNifti, A_subnormal_sform_entry_reads_with_no_ITK_or_VNL_lines_on_stderr) {
  // Found by the nifti campaign: srow_y[0] = 3.2e-42 makes VNL's SVD in ITK's reader fail to
  // converge and print five lines with its source path per call; the matrix is valid (its axes
  // are orthonormal within our check) and is read as given.
  TempFolder folder;
  const std::string path = writeSmallNifti(folder);
  const float x[4] = {-0.9f, 0.f, 0.f, 3.f}, y[4] = {3.2e-42f, -1.1f, 0.f, -4.f}, z[4] = {0.f, 0.f, 2.f, 10.f};
  const float pixdim[4] = {1.f, 0.9f, 1.1f, 2.f};
  patch(path, FIELD(qform_code), std::int16_t(0));
  patch(path, FIELD(sform_code), std::int16_t(1));
  patch(path, FIELD(srow_x), x);
  patch(path, FIELD(srow_y), y);
  patch(path, FIELD(srow_z), z);
  patch(path, FIELD(pixdim), pixdim);
  testing::internal::CaptureStderr();
  const ImageU8 mask = readNiftiMask(path);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "");
  EXPECT_NEAR(mask.geometry.spacing.x, 0.9, 1e-6);
  EXPECT_NEAR(mask.geometry.spacing.y, 1.1, 1e-6);
  EXPECT_NEAR(mask.geometry.spacing.z, 2.0, 1e-6);
  EXPECT_NEAR(mask.geometry.origin.x, -3.0, 1e-5); // RAS (3, -4, 10) is LPS (-3, 4, 10)
  EXPECT_NEAR(mask.geometry.origin.y, 4.0, 1e-5);
}

TEST(CorruptNifti, Labels_beyond_the_six_index_bits_are_refused_naming_the_voxel) {
  TempFolder folder;
  ImageF image(test::makeGeometry(4, 4, 4), 0.f);
  image.at(1, 2, 3) = 200.f;
  writeNifti(image, folder / "t1.nii.gz");
  const std::string message = inputErrorOf([&] { readNiftiLabels(folder / "t1.nii.gz", 63, "not a tumor index"); });
  expectRefused(message, folder / "t1.nii.gz", "voxel (1, 2, 3) holds 200");
  image.at(1, 2, 3) = 0.5f;
  writeNifti(image, folder / "half.nii.gz");
  expectRefused(inputErrorOf([&] { readNiftiLabels(folder / "half.nii.gz", 63, "x"); }), folder / "half.nii.gz", "holds 0.5");
}

// ---- DICOM: a small series from our writer with one attribute replaced.

namespace {

/// Writes a 3-slice series whose datasets `edit` changes, and returns the scanner's error.
std::string scanErrorWith(const TempFolder& folder, const std::function<void(DcmItem&)>& edit, bool multiFrame = false) {
  DicomWriteOptions options;
  options.multiFrame = multiFrame;
  options.extraAttributes = [&](DcmItem& ds, int) { edit(ds); };
  writeDicomSeries(ImageF(test::makeGeometry(8, 8, 3), 1.f), folder.path(), options);
  return inputErrorOf([&] { readDicomVolume(scanDicom(folder.path()).series.at(0)); });
}

std::function<void(DcmItem&)> setString(const DcmTagKey& tag, const std::string& value) {
  return [tag, value](DcmItem& ds) { ds.putAndInsertString(tag, value.c_str()); };
}

} // namespace

TEST(CorruptDicom, Orientation_that_is_not_two_finite_orthonormal_vectors_is_refused) {
  for (const char* iop : {"nan\\0\\0\\0\\1\\0", "inf\\0\\0\\0\\1\\0", "1e308\\0\\0\\0\\1\\0", "0\\0\\0\\0\\0\\0", "1\\0\\0\\1\\0\\0",
                          "2\\0\\0\\0\\1\\0"}) {
    SCOPED_TRACE(iop);
    TempFolder folder;
    expectRefused(scanErrorWith(folder, setString(DCM_ImageOrientationPatient, iop)), folder.path(), "ImageOrientationPatient");
  }
}

TEST(CorruptDicom, Non_finite_positions_and_absurd_spacings_are_refused_naming_the_field) {
  {
    TempFolder folder;
    expectRefused(scanErrorWith(folder, setString(DCM_ImagePositionPatient, "nan\\0\\0")), folder.path(), "ImagePositionPatient");
  }
  for (const char* spacing : {"inf\\1", "1e-300\\1", "0\\1", "1\\-1"}) {
    SCOPED_TRACE(spacing);
    TempFolder folder;
    expectRefused(scanErrorWith(folder, setString(DCM_PixelSpacing, spacing)), folder.path(), "PixelSpacing");
  }
  TempFolder folder; // legacy multi-frame: frames stacked every SliceThickness
  const auto legacy = [](DcmItem& ds) {
    ds.findAndDeleteElement(DCM_PerFrameFunctionalGroupsSequence);
    ds.findAndDeleteElement(DCM_SharedFunctionalGroupsSequence);
    ds.putAndInsertString(DCM_SliceThickness, "1e308");
  };
  expectRefused(scanErrorWith(folder, legacy, true), folder.path(), "SliceThickness");
}

TEST(CorruptDicom, Declared_pixel_bytes_beyond_the_file_are_refused_before_allocating) {
  const std::pair<std::function<void(DcmItem&)>, const char*> cases[] = {
      {setString(DCM_NumberOfFrames, "65536"), "declared"},
      {setString(DCM_NumberOfFrames, "10000000"), "NumberOfFrames"},
      {setString(DCM_NumberOfFrames, "2147483647"), "NumberOfFrames"},
      {[](DcmItem& ds) {
         ds.putAndInsertUint16(DCM_Rows, 32768);
         ds.putAndInsertUint16(DCM_Columns, 32768);
       },
       "declared"},
  };
  for (const auto& [edit, field] : cases) {
    TempFolder folder;
    // scanDicom alone: the refusal comes from the header, before any pixel is read.
    const std::string message = inputErrorOf([&] {
      DicomWriteOptions options;
      options.extraAttributes = [&](DcmItem& ds, int) { edit(ds); };
      writeDicomSeries(ImageF(test::makeGeometry(8, 8, 1), 1.f), folder.path(), options);
      scanDicom(folder.path());
    });
    expectRefused(message, folder / "IM0001.dcm", field);
  }
}

TEST(CorruptDicom, Latin_1_strings_are_converted_to_UTF_8_and_invalid_bytes_escaped) {
  TempFolder latin;
  DicomWriteOptions options;
  options.extraAttributes = [](DcmItem& ds, int) {
    ds.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 100");
    ds.putAndInsertString(DCM_SeriesDescription, "T1 \xE9t\xE9");
  };
  writeDicomSeries(ImageF(test::makeGeometry(4, 4, 1), 1.f), latin.path(), options);
  EXPECT_EQ(scanDicom(latin.path()).series.at(0).description, "T1 \xC3\xA9t\xC3\xA9"); // "T1 été" in UTF-8

  TempFolder broken;
  options.extraAttributes = [](DcmItem& ds, int) {
    ds.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 192"); // says UTF-8, holds a stray byte
    ds.putAndInsertString(DCM_SeriesDescription, "T1 \xFF");
  };
  writeDicomSeries(ImageF(test::makeGeometry(4, 4, 1), 1.f), broken.path(), options);
  EXPECT_EQ(scanDicom(broken.path()).series.at(0).description, "T1 \\xFF");
}

TEST(CorruptNifti, A_valid_sform_ITK_refuses_past_3e4_mm_is_reported_as_ITKs_refusal) {
  TempFolder folder;
  const std::string path = writeSmallNifti(folder);
  const float x[4] = {-1.f, 0.f, 0.f, 5e4f}, y[4] = {0.f, -1.f, 0.f, 5e4f}, z[4] = {0.f, 0.f, 1.f, 5e4f};
  patch(path, FIELD(qform_code), std::int16_t(0));
  patch(path, FIELD(sform_code), std::int16_t(1));
  patch(path, FIELD(srow_x), x);
  patch(path, FIELD(srow_y), y);
  patch(path, FIELD(srow_z), z);
  expectRefused(readError(path), path, "ITK 5.2 refuses this valid header");
}

TEST(CorruptNifti, A_valid_sform_of_small_voxels_ITK_refuses_nearer_the_origin_is_reported_as_ITKs_refusal_not_as_corrupt) {
  // Found while trying issue 14's qhull case: 1e-3 mm voxels 300 mm from the origin fail ITK
  // 5.2's orthonormality test just as 1 mm voxels do past 3e4 mm; it said "corrupt NIfTI header".
  TempFolder folder;
  const std::string path = writeSmallNifti(folder);
  const float x[4] = {1e-3f, 0.f, 0.f, 300.f}, y[4] = {0.f, 1e-3f, 0.f, -300.f}, z[4] = {0.f, 0.f, 1e-3f, 300.f};
  for (const int axis : {1, 2, 3}) patch(path, FIELD(pixdim) + std::size_t(axis) * sizeof(float), 1e-3f);
  patch(path, FIELD(qform_code), std::int16_t(0));
  patch(path, FIELD(sform_code), std::int16_t(1));
  patch(path, FIELD(srow_x), x);
  patch(path, FIELD(srow_y), y);
  patch(path, FIELD(srow_z), z);
  const std::string message = readError(path);
  expectRefused(message, path, "ITK 5.2 refuses this valid header");
  EXPECT_EQ(message.find("corrupt"), std::string::npos) << message;
  // A sform whose axes are not orthogonal is still called corrupt.
  const float skewed[4] = {1e-3f, 1e-3f, 0.f, 300.f};
  patch(path, FIELD(srow_x), skewed);
  EXPECT_EQ(readError(path).find("ITK 5.2 refuses this valid header"), std::string::npos);
}

TEST(CorruptDicom, A_header_element_claiming_more_bytes_than_the_file_holds_is_not_loaded_to_classify_the_file) {
  // Found by tv_fuzz_rtstruct: a file cut inside SOPClassUID, whose length field says
  // 872,415,262 bytes. DCMTK keeps the element of a file it could not finish; asking it for
  // its value allocated the claimed length (cleared, under ASan: 44 s per input).
  test::TempFolder folder;
  std::string bytes("\x08\x00\x05\x00\x0a\x00\x00\x00ISO_IR 100", 18);
  bytes += std::string("\x08\x00\x16\x00\x1e\x00\x00\x34", 8) + std::string(40, '4');
  test::writeText(folder / "cut.dcm", bytes);
  DcmFileFormat file;
  EXPECT_TRUE(file.loadFileUntilTag((folder / "cut.dcm").c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength, ERM_autoDetect,
                                    DCM_PixelData)
                  .bad());
  DcmElement* element = nullptr;
  ASSERT_TRUE(file.getDataset()->findAndGetElement(DCM_SOPClassUID, element).good());
  EXPECT_EQ(element->getLengthField(), 0x3400001Eu);
  EXPECT_EQ(dicom::getShortString(*file.getDataset(), DCM_SOPClassUID), "");
  EXPECT_FALSE(element->valueLoaded()); // nothing was allocated for it
  EXPECT_EQ(dicom::getShortString(*file.getDataset(), DCM_SpecificCharacterSet, 16), "ISO_IR 100");
  // The scanner refuses it as unreadable, naming it.
  const std::string message = test::inputErrorOf([&] { scanDicom(folder / "cut.dcm"); });
  EXPECT_EQ(message.rfind(folder / "cut.dcm: not a readable DICOM file", 0), 0u) << message;
}
