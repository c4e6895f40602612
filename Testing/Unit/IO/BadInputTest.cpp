// Bad input stops at the IO boundary with one clear line naming the file and the problem,
// and nothing is allocated for absurd sizes.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "Core/MemoryLimits.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/DicomVolumeReader.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace tv;
using tv::test::inputErrorOf;
using tv::test::TempFolder;

namespace {

void writeSmallSeries(const std::string& folder, std::size_t slices = 3) {
  const Geometry g = test::makeGeometry(8, 8, slices);
  writeDicomSeries(test::makeVolume(g, [](std::size_t i, std::size_t, std::size_t) { return float(i); }), folder,
                   DicomWriteOptions{});
}

void contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << text << "' lacks '" << part << "'";
}

} // namespace

TEST(BadInput, A_truncated_file_is_an_error_naming_the_file) {
  TempFolder folder;
  writeSmallSeries(folder.path());
  const std::string victim = folder / "IM0002.dcm";
  fs::resize_file(victim, fs::file_size(victim) - 60);
  const std::string message = inputErrorOf([&] { readDicomVolume(scanDicom(folder.path()).series.at(0)); });
  contains(message, victim);
  contains(message, "truncated");
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(BadInput, Absurd_dimensions_are_refused_before_allocating) {
  TempFolder folder;
  writeSmallSeries(folder.path(), 2);
  for (const auto& e : fs::directory_iterator(folder.path())) {
    DcmFileFormat file;
    ASSERT_TRUE(file.loadFile(e.path().c_str()).good());
    file.getDataset()->putAndInsertUint16(DCM_Rows, 65535);
    file.getDataset()->putAndInsertUint16(DCM_Columns, 65535);
    ASSERT_TRUE(file.saveFile(e.path().c_str()).good());
  }
  // Refused by the scanner: the header declares 8.6 GB of pixels in a file of about 1 KB.
  const std::string message = inputErrorOf([&] { readDicomVolume(scanDicom(folder.path()).series.at(0)); });
  contains(message, "65535x65535");
  contains(message, "declared");
  contains(message, folder.path());
}

TEST(BadInput, Sizes_beyond_available_memory_are_refused) {
  const std::size_t available = availableMemoryBytes();
  ASSERT_GT(available, 0u);
  // 40000 x 40000 x 1 float voxels fit the caps' dimension limit but, at 4 bytes each, need
  // 6.4 GB; with 16-byte voxels the cap on voxel count is not reached yet memory is.
  const std::string message = inputErrorOf([&] { checkAllocation("big.nii", {40000, 40000, 1}, available / 1000000); });
  contains(message, "big.nii");
  contains(message, "available");
}

TEST(BadInput, An_absurd_NIfTI_header_is_refused_before_allocating) {
  TempFolder folder;
  const std::string path = folder / "absurd.nii";
  writeNifti(ImageF(test::makeGeometry(2, 2, 2), 1.0f), path);
  {
    // dim[1..3] of the NIfTI-1 header at byte 42: 30000^3 voxels.
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    const short dims[3] = {30000, 30000, 30000};
    f.seekp(42);
    f.write(reinterpret_cast<const char*>(dims), sizeof dims);
  }
  const std::string message = inputErrorOf([&] { readNiftiFloat(path); });
  contains(message, path);
  contains(message, "absurd image dimensions 30000x30000x30000");
}

TEST(BadInput, An_empty_folder_is_an_error) {
  TempFolder folder;
  const std::string message = inputErrorOf([&] { scanDicom(folder.path()); });
  contains(message, folder.path());
  contains(message, "folder is empty");
}

TEST(BadInput, A_missing_path_is_an_error) {
  contains(inputErrorOf([] { scanDicom("/nonexistent/tumorvis"); }), "/nonexistent/tumorvis: no such file or folder");
}

TEST(BadInput, A_text_file_is_not_DICOM) {
  TempFolder folder;
  const std::string path = folder / "notes.txt";
  std::ofstream(path) << "This is not a DICOM file.\nIt has two lines.\n";
  const std::string message = inputErrorOf([&] { scanDicom(path); });
  contains(message, path);
  contains(message, "not a");
}

TEST(BadInput, A_folder_of_non_DICOM_files_is_an_error_and_strays_beside_a_series_are_skipped) {
  TempFolder junk;
  std::ofstream(junk / "a.txt") << "hello";
  std::ofstream(junk / "b.bin") << std::string(300, '\x01');
  contains(inputErrorOf([&] { scanDicom(junk.path()); }), "no DICOM image among 2 files");

  TempFolder mixed;
  writeSmallSeries(mixed.path());
  std::ofstream(mixed / "README") << "series exported by hand";
  const DicomScanResult scan = scanDicom(mixed.path());
  ASSERT_EQ(scan.series.size(), 1u);
  EXPECT_EQ(scan.series[0].slices.size(), 3u);
  ASSERT_EQ(scan.skipped.size(), 1u);
  contains(scan.skipped[0], "README");
}

TEST(BadInput, A_codec_DCMTK_lacks_gives_codec_unavailable) {
  TempFolder folder;
  writeSmallSeries(folder.path(), 1);
  const std::string path = folder / "IM0001.dcm";
  {
    // Re-wrap the slice as JPEG 2000 (encapsulated): DCMTK has no JPEG 2000 decoder.
    DcmFileFormat file;
    ASSERT_TRUE(file.loadFile(path.c_str()).good());
    DcmDataset* ds = file.getDataset();
    ds->findAndDeleteElement(DCM_PixelData);
    auto* sequence = new DcmPixelSequence(DcmTag(DCM_PixelData, EVR_OB));
    sequence->insert(new DcmPixelItem(DcmTag(DCM_Item, EVR_OB))); // empty offset table
    auto* fragment = new DcmPixelItem(DcmTag(DCM_Item, EVR_OB));
    const Uint8 bytes[16] = {0xFF, 0x4F, 0xFF, 0x51};
    fragment->putUint8Array(bytes, sizeof bytes);
    sequence->insert(fragment);
    auto* pixels = new DcmPixelData(DCM_PixelData);
    pixels->putOriginalRepresentation(EXS_JPEG2000LosslessOnly, nullptr, sequence);
    ds->insert(pixels, true);
    ASSERT_TRUE(file.saveFile(path.c_str(), EXS_JPEG2000LosslessOnly).good());
  }
  const std::string message = inputErrorOf([&] { readDicomVolume(scanDicom(folder.path()).series.at(0)); });
  contains(message, path);
  contains(message, "codec unavailable");
  contains(message, "JPEG 2000");
}

TEST(BadInput, Loading_one_of_several_series_without_a_uid_asks_for_one) {
  TempFolder folder;
  DicomWriteOptions a, b;
  a.uidSeed = "a";
  a.fileNamePrefix = "A";
  b.uidSeed = "b";
  b.fileNamePrefix = "B";
  const Geometry g = test::makeGeometry(4, 4, 2);
  writeDicomSeries(ImageF(g, 1.0f), folder.path(), a);
  writeDicomSeries(ImageF(g, 2.0f), folder.path(), b);
  const VolumeListing listing = describeVolumes(folder.path());
  contains(inputErrorOf([&] { loadVolume(listing, ""); }), "2 series found; choose one with --series");
  contains(inputErrorOf([&] { loadVolume(listing, "9.9.9"); }), "9.9.9: no series with this UID");
}
