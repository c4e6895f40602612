// `tumorvis study import` as a clinician runs it on an archive export: the sample study's
// series and its masks as DICOM SEG objects, flat and shuffled, come back as the same study
// (same UIDs per role, same masks voxel for voxel, same tumor index).
#include "Fixtures/SampleStudyCache.h"
#include "Fixtures/TestFixtures.h"

#include "IO/DicomSegWriter.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>

#include <filesystem>
#include <fstream>
#include <functional>

namespace fs = std::filesystem;
using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

/// Copies every DICOM file of the sample study into one flat folder under opaque names in an
/// order unrelated to series or slices, as an archive export or a PACS download lays them out;
/// `keep(tp, kind)` false leaves a series out.
void flattenSeries(const StudyManifest& sample, const std::string& archive,
                   const std::function<bool(int, int)>& keep = [](int, int) { return true; }) {
  fs::create_directories(archive);
  std::vector<fs::path> files;
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k)
      if (keep(t, k))
        for (const auto& entry : fs::directory_iterator(sample.timePoints[std::size_t(t)].series[std::size_t(k)].folder))
          files.push_back(entry.path());
  for (std::size_t n = 0; n < files.size(); ++n) {
    const std::size_t shuffled = (n * 7919) % files.size(); // 7919 is prime, coprime to the count
    fs::copy_file(files[n], fs::path(archive) / ("IMG" + std::to_string(shuffled)));
  }
}

/// Each series' mask as a DICOM SEG on that series' grid, as a segmentation tool exports it.
void writeSegmentations(const StudyManifest& sample, const std::string& archive,
                        const std::function<bool(int, int)>& keep = [](int, int) { return true; }) {
  int n = 0;
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) {
      if (!keep(t, k)) continue;
      const StudySeriesEntry& s = sample.timePoints[std::size_t(t)].series[std::size_t(k)];
      const DicomSeries series = scanDicom(s.folder).series.at(0);
      DicomSegDocument document = segDocumentFor(series);
      document.uidSeed = "cli-import-test/" + s.uid;
      document.segments.push_back(DicomSegSegment{"tumor"});
      addMaskFrames(document, 1, readNiftiMask(s.mask), series);
      writeDicomSeg(document, archive + "/SEG" + std::to_string(n++));
    }
}

} // namespace

TEST(CliStudyImport, A_flat_shuffled_export_with_SEG_objects_imports_back_to_the_same_study) {
  test::TempFolder folder;
  if (!test::copyCachedSampleStudy(folder / "sample")) {
    ASSERT_EQ(test::runCommand(kTumorvis + " sample-data " + folder / "sample").status, 0);
  }
  const StudyManifest sample = readStudyManifest(folder / "sample");
  flattenSeries(sample, folder / "archive");
  writeSegmentations(sample, folder / "archive");
  std::ofstream(folder / "archive/README.txt") << "exported by a PACS viewer\n";

  const auto r = test::runCommand(kTumorvis + " study import " + folder / "archive" + " -o " + folder / "study" + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("1 files skipped"), std::string::npos) << r.err; // the README, listed, not imported
  EXPECT_EQ(nlohmann::json::parse(r.out).at("format"), "tumorvis-study");
  const StudyManifest imported = readStudyManifest(folder / "study");
  EXPECT_EQ(imported.patientId, sample.patientId);
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(imported.timePoints[std::size_t(t)].date, sample.timePoints[std::size_t(t)].date);
    for (int k = 0; k < 3; ++k) {
      const auto& a = imported.timePoints[std::size_t(t)].series[std::size_t(k)];
      const auto& b = sample.timePoints[std::size_t(t)].series[std::size_t(k)];
      EXPECT_EQ(a.uid, b.uid) << t << " " << k;
      ASSERT_FALSE(a.mask.empty()) << t << " " << k;
      EXPECT_EQ(readNiftiMask(a.mask).voxels, readNiftiMask(b.mask).voxels) << t << " " << k;
    }
  }
  // The imported study is a study like the sample: the same tumor index through the true transforms.
  for (const std::string name : {"sample", "study"})
    ASSERT_EQ(test::runCommand(kTumorvis + " index --study " + folder / name + " --transforms " + folder / "sample/truth" +
                               " -o " + folder / (name + "_index.nii.gz")).status, 0);
  EXPECT_EQ(readNiftiMask(folder / "study_index.nii.gz").voxels, readNiftiMask(folder / "sample_index.nii.gz").voxels);
}

TEST(CliStudyImport, An_ambiguous_role_exits_2_listing_the_candidates_and_role_settles_it) {
  test::TempFolder folder;
  if (!test::copyCachedSampleStudy(folder / "sample")) {
    ASSERT_EQ(test::runCommand(kTumorvis + " sample-data " + folder / "sample").status, 0);
  }
  const StudyManifest sample = readStudyManifest(folder / "sample");
  // Declare the baseline T2 a T1 as well: two T1 candidates on the first date.
  const std::string t2 = sample.timePoints[0].series[SeriesT2].uid;
  const auto r = test::runCommand(kTumorvis + " study import " + folder / "sample" + " -o " + folder / "study" +
                                  " --role " + t2 + "=T1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("2 T1 candidates"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(sample.timePoints[0].series[SeriesT1].uid), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no T2 series"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder / "study"));
  const auto settled = test::runCommand(kTumorvis + " study import " + folder / "sample" + " -o " + folder / "study" +
                                        " --role " + t2 + "=T1 --role " + sample.timePoints[0].series[SeriesT1].uid + "=T2");
  ASSERT_EQ(settled.status, 0) << settled.err;
  EXPECT_EQ(readStudyManifest(folder / "study").timePoints[0].series[SeriesT1].uid, t2);
}

/// Sets StudyDate and SeriesDate of every DICOM file of a folder, as when the PET of a visit
/// was acquired on another day than its MR.
void redate(const std::string& folder, const std::string& date) {
  for (const auto& entry : fs::directory_iterator(folder)) {
    DcmFileFormat file;
    ASSERT_TRUE(file.loadFile(entry.path().c_str()).good()) << entry.path();
    file.loadAllDataIntoMemory(); // DCMTK reads pixel data lazily from the file it then overwrites
    file.getDataset()->putAndInsertString(DCM_StudyDate, date.c_str());
    file.getDataset()->putAndInsertString(DCM_SeriesDate, date.c_str());
    ASSERT_TRUE(file.saveFile(entry.path().c_str()).good()) << entry.path();
  }
}

TEST(CliStudyImport, A_patient_without_follow_up_PET_and_a_PET_two_days_after_the_MR_imports_and_indexes) {
  test::TempFolder folder;
  if (!test::copyCachedSampleStudy(folder / "sample")) {
    ASSERT_EQ(test::runCommand(kTumorvis + " sample-data " + folder / "sample").status, 0);
  }
  const StudyManifest sample = readStudyManifest(folder / "sample");
  // The baseline PET two days after the baseline MR (20260105): the same visit.
  redate(sample.timePoints[0].series[SeriesPet].folder, "20260107");
  auto withoutFollowUpPet = [](int t, int k) { return !(t == 1 && k == SeriesPet); };
  flattenSeries(sample, folder / "archive", withoutFollowUpPet);
  writeSegmentations(sample, folder / "archive", withoutFollowUpPet);

  const auto r = test::runCommand(kTumorvis + " study import " + folder / "archive" + " -o " + folder / "study");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("20260406: no PET series: absent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("20260105..20260107"), std::string::npos) << r.out;
  const StudyManifest imported = readStudyManifest(folder / "study");
  EXPECT_EQ(imported.timePoints[0].series[SeriesPet].uid, sample.timePoints[0].series[SeriesPet].uid);
  EXPECT_FALSE(imported.timePoints[1].series[SeriesPet].present());
  EXPECT_TRUE(imported.timePoints[1].series[SeriesT2].present());
  // Without the visit window the PET's date is a visit of its own: three visits, a choice to make.
  const auto strict = test::runCommand(kTumorvis + " study import " + folder / "archive" + " -o " + folder / "strict --visit-days 0");
  EXPECT_EQ(strict.status, 2);
  EXPECT_NE(strict.err.find("3 visits"), std::string::npos) << strict.err;

  // Its tumor index is the sample's with the follow-up PET bit (bit 5) empty: the sample's
  // ground truth, through the true transforms.
  const auto index = test::runCommand(kTumorvis + " index --study " + folder / "study" + " --transforms " +
                                      folder / "sample/truth" + " -o " + folder / "study_index.nii.gz");
  ASSERT_EQ(index.status, 0) << index.err;
  EXPECT_NE(index.err.find("no pet-2 series"), std::string::npos) << index.err;
  ASSERT_EQ(test::runCommand(kTumorvis + " index --study " + folder / "sample" + " --transforms " + folder / "sample/truth" +
                             " -o " + folder / "sample_index.nii.gz").status, 0);
  std::vector<std::uint8_t> expected = readNiftiMask(folder / "sample_index.nii.gz").voxels;
  for (auto& v : expected) v = std::uint8_t(v & ~(1u << 5));
  EXPECT_EQ(readNiftiMask(folder / "study_index.nii.gz").voxels, expected);
  // No transform is needed or written for the absent series.
  fs::remove(folder / "sample/truth/tp2_PET_from_reference.tfm");
  const auto written = test::runCommand(kTumorvis + " index --study " + folder / "study" + " --transforms " + folder / "sample/truth" +
                                        " --transforms-out " + folder / "tfm -o " + folder / "again.nii.gz");
  ASSERT_EQ(written.status, 0) << written.err;
  EXPECT_TRUE(fs::exists(folder / "tfm/tp2_T2_from_reference.tfm"));
  EXPECT_FALSE(fs::exists(folder / "tfm/tp2_PET_from_reference.tfm"));
}

TEST(CliStudyImport, Bad_arguments_exit_2_before_any_work) {
  test::TempFolder folder;
  fs::create_directories(folder / "empty");
  EXPECT_EQ(test::runCommand(kTumorvis + " study import " + folder / "empty" + " -o " + folder / "s").status, 2);
  EXPECT_EQ(test::runCommand(kTumorvis + " study import " + folder / "missing" + " -o " + folder / "s").status, 2);
  // Bad options are refused before the folder is read (an empty folder would say so instead).
  const auto role = test::runCommand(kTumorvis + " study import " + folder / "empty" + " -o " + folder / "s --role X");
  EXPECT_EQ(role.status, 2);
  EXPECT_NE(role.err.find("--role takes SERIES_UID=VALUE"), std::string::npos) << role.err;
  const auto date = test::runCommand(kTumorvis + " study import " + folder / "empty" + " -o " + folder / "s --reference-date 2024");
  EXPECT_EQ(date.status, 2);
  EXPECT_NE(date.err.find("YYYYMMDD"), std::string::npos) << date.err;
  const auto parent = test::runCommand(kTumorvis + " study import " + folder / "empty" + " -o " + folder / "missing/s");
  EXPECT_EQ(parent.status, 2);
  EXPECT_NE(parent.err.find("parent folder does not exist"), std::string::npos) << parent.err;
  EXPECT_EQ(test::runCommand(kTumorvis + " study frobnicate").status, 2);
  EXPECT_FALSE(fs::exists(folder / "s"));
}
