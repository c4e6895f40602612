// tumorvis seg export / import and info on segmentation objects, as a user runs them: a tumor
// index over a small synthetic DICOM series goes out as DICOM SEG (validated by dciodvfy) and
// comes back voxel for voxel; bad objects exit 2 with one line naming the file.
#include "Fixtures/TestFixtures.h"

#include "IO/DicomSegWriter.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/NiftiIO.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

/// A 14 x 12 x 9 oblique MR series and a tumor index on its grid with every bit used.
class CliSeg : public ::testing::Test {
protected:
  void SetUp() override {
    const Geometry g = test::makeGeometry(14, 12, 9, {1.0, 1.5, 2.0}, {-10, 5, 30}, test::rotation(12.0, {0, 0.6, 0.8}));
    DicomWriteOptions options;
    options.uidSeed = "cli-seg";
    writeDicomSeries(test::makeVolume(g, [](std::size_t i, std::size_t, std::size_t) { return float(i); }), series(), options);
    reference = scanDicom(series()).series.front();
    index = ImageU8(reference.geometry, 0);
    for (std::size_t k = 0; k < 9; ++k)
      for (std::size_t j = 0; j < 12; ++j)
        for (std::size_t i = 0; i < 14; ++i) {
          const glm::dvec3 p(i, j, k);
          int bits = 0;
          if (glm::length(p - glm::dvec3(5, 5, 4)) < 3.5) bits |= 1;                // T1, tp 1
          if (glm::length(p - glm::dvec3(7, 6, 4)) < 3.0) bits |= 2;                // T2, tp 1
          if (k >= 3 && k <= 5 && i >= 4 && i <= 9 && j >= 4 && j <= 7) bits |= 4;  // PET, tp 1
          if (glm::length(p - glm::dvec3(6, 5, 5)) < 2.5) bits |= 8 | 32;           // T1, PET tp 2
          index.at(i, j, k) = std::uint8_t(bits);
        }
    writeNifti(index, indexPath());
  }
  std::string series() const { return folder / "series"; }
  std::string indexPath() const { return folder / "index.nii.gz"; }
  /// Voxels where the index's bits satisfy `inside` differ from the mask in how many voxels.
  template <typename F>
  std::size_t differences(const std::string& maskPath, F inside) const {
    const ImageU8 mask = readNiftiMask(maskPath);
    EXPECT_TRUE(mask.geometry.sameGrid(index.geometry, 1e-3));
    std::size_t n = 0, set = 0;
    for (std::size_t v = 0; v < mask.voxels.size(); ++v) {
      n += (mask.voxels[v] != 0) != inside(index.voxels[v]);
      set += mask.voxels[v] != 0;
    }
    EXPECT_GT(set, 0u);
    return n;
  }
  test::CommandResult run(const std::string& arguments) const { return test::runCommand(kTumorvis + " " + arguments); }

  test::TempFolder folder;
  DicomSeries reference;
  ImageU8 index;
};

void expectOneLineError(const test::CommandResult& r, const std::string& file, const std::string& problem) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
}

} // namespace

TEST_F(CliSeg, Export_then_import_gives_back_every_mask_voxel_of_both_time_points) {
  ASSERT_EQ(run("seg export " + indexPath() + " --reference " + series() + " -o " + folder / "tp1.dcm").status, 0);
  const char* labels[] = {"T1", "T2", "PET"};
  for (int kind = 0; kind < 3; ++kind) {
    const std::string mask = folder / (std::string(labels[kind]) + ".nii.gz");
    const auto r = run("seg import " + folder / "tp1.dcm" + " --reference " + series() + " --segment " + labels[kind] +
                       " -o " + mask);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(differences(mask, [kind](int bits) { return (bits >> kind) & 1; }), 0u) << labels[kind];
  }
  const auto r2 = run("seg export " + indexPath() + " --reference " + series() + " --timepoint 2 --regions -o " +
                      folder / "tp2.dcm");
  ASSERT_EQ(r2.status, 0) << r2.err;
  ASSERT_EQ(run("seg import " + folder / "tp2.dcm" + " --reference " + series() + " --segment T1+PET -o " +
                folder / "both.nii.gz").status, 0);
  EXPECT_EQ(differences(folder / "both.nii.gz", [](int bits) { return ((bits >> 3) & 7) == 5; }), 0u);
}

TEST_F(CliSeg, An_exported_SEG_validates_under_dciodvfy_without_errors) {
  ASSERT_EQ(run("seg export " + indexPath() + " --reference " + series() + " --regions -o " + folder / "seg.dcm").status, 0);
  const auto r = test::runCommand("dciodvfy " + folder / "seg.dcm");
  const std::string report = r.out + r.err;
  EXPECT_NE(report.find("Segmentation"), std::string::npos) << report; // it did read the object
  std::istringstream lines(report);
  std::string line;
  while (std::getline(lines, line)) EXPECT_NE(line.rfind("Error", 0), 0u) << line;
}

TEST_F(CliSeg, Info_lists_the_SEG_with_its_segments_and_referenced_series) {
  ASSERT_EQ(run("seg export " + indexPath() + " --reference " + series() + " -o " + folder / "series/seg.dcm").status, 0);
  const auto r = run("info --json " + series());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["series"].size(), 1u);
  ASSERT_EQ(j["segmentations"].size(), 1u);
  const auto& s = j["segmentations"][0];
  EXPECT_EQ(s["kind"], "SEG");
  EXPECT_EQ(s["path"], folder / "series/seg.dcm");
  EXPECT_EQ(s["referenced_series"], reference.seriesInstanceUid);
  ASSERT_EQ(s["segments"].size(), 3u);
  EXPECT_EQ(s["segments"][2]["number"], 3);
  EXPECT_EQ(s["segments"][2]["label"], "PET");
  EXPECT_TRUE(j["skipped"].empty());
  const auto text = run("info " + folder / "series/seg.dcm");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("PET"), std::string::npos) << text.out;
}

TEST_F(CliSeg, A_SEG_of_another_series_exits_2_with_one_line) {
  DicomWriteOptions options;
  options.uidSeed = "another";
  writeDicomSeries(test::makeVolume(reference.geometry, [](std::size_t, std::size_t, std::size_t) { return 0.f; }),
                   folder / "other", options);
  ASSERT_EQ(run("seg export " + indexPath() + " --reference " + folder / "other" + " -o " + folder / "seg.dcm").status, 0);
  expectOneLineError(run("seg import " + folder / "seg.dcm" + " --reference " + series() + " --segment 1 -o " +
                         folder / "m.nii.gz"),
                     folder / "seg.dcm", "references series");
  EXPECT_FALSE(fs::exists(folder / "m.nii.gz"));
}

TEST_F(CliSeg, Empty_segments_off_grid_frames_and_truncated_files_exit_2_with_one_line) {
  DicomSegDocument document = segDocumentFor(reference);
  DicomSegSegment gtv, empty;
  gtv.label = "GTV";
  empty.label = "nothing";
  document.segments = {gtv, empty};
  ImageU8 t1 = index;
  for (auto& v : t1.voxels) v &= 1;
  addMaskFrames(document, 1, t1, reference);
  writeDicomSeg(document, folder / "empty.dcm");
  expectOneLineError(run("seg import " + folder / "empty.dcm" + " --reference " + series() + " --segment nothing -o " +
                         folder / "m.nii.gz"),
                     folder / "empty.dcm", "is empty");
  expectOneLineError(run("seg import " + folder / "empty.dcm" + " --reference " + series() + " -o " + folder / "m.nii.gz"),
                     folder / "empty.dcm", "choose one with --segment");

  // 0.65 of a slice spacing below the first slice: nearer to no slice than half a spacing.
  document.frames.front().position = reference.slices.front().position - reference.geometry.direction[2] * 1.3;
  writeDicomSeg(document, folder / "off.dcm");
  expectOneLineError(run("seg import " + folder / "off.dcm" + " --reference " + series() + " --segment GTV -o " +
                         folder / "m.nii.gz"),
                     folder / "off.dcm", "off the reference slices");

  fs::copy_file(folder / "empty.dcm", folder / "cut.dcm");
  fs::resize_file(folder / "cut.dcm", fs::file_size(folder / "empty.dcm") * 3 / 4);
  expectOneLineError(run("seg import " + folder / "cut.dcm" + " --reference " + series() + " -o " + folder / "m.nii.gz"),
                     folder / "cut.dcm", "truncated");
  EXPECT_FALSE(fs::exists(folder / "m.nii.gz"));
}

TEST_F(CliSeg, Export_of_an_index_on_another_grid_exits_2_and_writes_nothing) {
  ImageU8 shifted = index;
  shifted.geometry.spacing.x *= 1.1;
  writeNifti(shifted, folder / "shifted.nii.gz");
  expectOneLineError(run("seg export " + folder / "shifted.nii.gz" + " --reference " + series() + " -o " + folder / "seg.dcm"),
                     folder / "shifted.nii.gz", "");
  EXPECT_FALSE(fs::exists(folder / "seg.dcm"));
  EXPECT_EQ(run("seg export " + indexPath() + " --reference " + series() + " --timepoint 3 -o " + folder / "seg.dcm").status, 2);
}

TEST(CliSegRtStruct, Seg_import_accepts_an_RTSTRUCT_and_rasterises_the_named_ROI) {
  // pydicom's rtstruct.dcm: ROI "patient" is the rectangle x -200..200, y -150..150 on z -200,
  // -190, -180; a 10 mm grid with centres 5 mm inside it has 40 x 30 voxels inside per slice.
  const std::string rtstruct = "/usr/lib/python3/dist-packages/pydicom/data/test_files/rtstruct.dcm";
  test::TempFolder folder;
  DicomWriteOptions options;
  options.seriesInstanceUid = "1.2.826.0.1.3680043.8.498.2010020400001.2.1.1";
  options.frameOfReferenceUid = "1.2.826.0.1.3680043.8.498.2010020400001.2";
  const Geometry g = test::makeGeometry(42, 32, 3, glm::dvec3(10.0), {-205.0, -155.0, -200.0});
  writeDicomSeries(test::makeVolume(g, [](std::size_t, std::size_t, std::size_t) { return 0.f; }), folder / "ct", options);
  const auto r = test::runCommand(kTumorvis + " seg import " + rtstruct + " --reference " + folder / "ct" +
                                  " --segment patient -o " + folder / "patient.nii.gz");
  ASSERT_EQ(r.status, 0) << r.err;
  std::size_t inside = 0;
  for (auto v : readNiftiMask(folder / "patient.nii.gz").voxels) inside += v != 0;
  EXPECT_EQ(inside, 3u * 40u * 30u);
  expectOneLineError(test::runCommand(kTumorvis + " seg import " + rtstruct + " --reference " + folder / "ct" +
                                      " --segment 'Isocenter 1' -o " + folder / "iso.nii.gz"),
                     rtstruct, "no CLOSED_PLANAR contour");
}
