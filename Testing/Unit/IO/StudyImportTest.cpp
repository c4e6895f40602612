// From an archive export (a flat folder of DICOM files of several series, dates and maybe
// patients) to a study: roles by sequence parameters, then keywords, and no silent guess.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "IO/DicomSegWriter.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/NiftiIO.h"
#include "IO/SeriesRole.h"
#include "IO/StudyImport.h"
#include "IO/StudyManifest.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace fs = std::filesystem;
using namespace tv;
using tv::test::TempFolder;

namespace {

MrSequenceParameters mr(double tr, double te, std::optional<double> ti = std::nullopt) {
  MrSequenceParameters p;
  p.repetitionTimeMs = tr;
  p.echoTimeMs = te;
  p.inversionTimeMs = ti;
  return p;
}

struct SeriesSpec {
  std::string modality, description, date;
  std::optional<double> tr{}, te{}, ti{};
  std::string patientId = "P1";
};

/// Writes a small series with the spec's headers into `folder` (file names prefixed so
/// that many series share one flat folder, as an archive export does); returns its UID.
std::string writeSeries(const std::string& folder, const SeriesSpec& spec, int number) {
  DicomWriteOptions o;
  o.modality = spec.modality;
  if (spec.modality == "PT") o.sopClassUid = "1.2.840.10008.5.1.4.1.1.128";
  o.seriesDescription = spec.description;
  o.studyDate = o.seriesDate = spec.date;
  o.patientId = spec.patientId;
  o.uidSeed = "import-test/" + spec.patientId + "/" + spec.date + "/" + std::to_string(number);
  o.studyInstanceUid = "1.2.826.0.1.3680043.10.1" + std::to_string(std::hash<std::string>{}(spec.patientId + spec.date) % 100000);
  o.seriesInstanceUid = "1.2.826.0.1.3680043.10.2." + std::to_string(number);
  o.seriesNumber = number;
  o.fileNamePrefix = "S" + std::to_string(number) + "_";
  o.extraAttributes = [spec](DcmItem& ds, int) {
    if (spec.tr) ds.putAndInsertString(DCM_RepetitionTime, std::to_string(*spec.tr).c_str());
    if (spec.te) ds.putAndInsertString(DCM_EchoTime, std::to_string(*spec.te).c_str());
    if (spec.ti) ds.putAndInsertString(DCM_InversionTime, std::to_string(*spec.ti).c_str());
  };
  const Geometry g = test::makeGeometry(8, 6, 4, glm::dvec3(1.5, 1.5, 3.0));
  writeDicomSeries(test::makeVolume(g, [number](std::size_t i, std::size_t j, std::size_t k) { return float(i + j + k + number); }),
                   folder, o);
  return o.seriesInstanceUid;
}

/// Two dates with T1 (MPRAGE-like), T2 (TSE) and PET each: the usual archive.
std::map<std::string, std::string> writeTwoTimePoints(const std::string& folder) {
  std::map<std::string, std::string> uids;
  int n = 1;
  for (const std::string date : {"20250310", "20240915"}) { // the later date written first
    uids[date + "/T1"] = writeSeries(folder, {"MR", "sag 3D", date, 2000, 3, 900}, n++);
    uids[date + "/T2"] = writeSeries(folder, {"MR", "ax tse", date, 5000, 100}, n++);
    uids[date + "/PET"] = writeSeries(folder, {"PT", "FET static", date}, n++);
  }
  return uids;
}

} // namespace

TEST(SeriesRole, Sequence_parameters_decide_the_weighting_before_any_keyword) {
  EXPECT_EQ(classifySeriesRole("MR", mr(2000, 3, 900), "").role, "T1");         // MPRAGE
  EXPECT_EQ(classifySeriesRole("MR", mr(500, 15), "").role, "T1");              // spin-echo T1
  EXPECT_EQ(classifySeriesRole("MR", mr(8, 3), "").role, "T1");                 // SPGR / FLASH
  EXPECT_EQ(classifySeriesRole("MR", mr(5000, 100), "").role, "T2");            // TSE T2
  EXPECT_EQ(classifySeriesRole("MR", mr(9000, 120, 2500), "").role, "T2");      // FLAIR
  EXPECT_EQ(classifySeriesRole("MR", mr(3000, 15), "T2 TSE").role, "");         // PD: parameters win over the name
  EXPECT_EQ(classifySeriesRole("MR", mr(500, 15), "AX T2 FLAIR").role, "T1");
  EXPECT_EQ(classifySeriesRole("PT", {}, "").role, "PET");
  EXPECT_EQ(classifySeriesRole("CT", {}, "T1").role, "");
}

TEST(SeriesRole, Without_TR_or_TE_keywords_of_description_and_protocol_decide) {
  EXPECT_EQ(classifySeriesRole("MR", {}, "t1_mprage_sag_p2").role, "T1");
  EXPECT_EQ(classifySeriesRole("MR", {}, "Ax T1+C").role, "T1");
  EXPECT_EQ(classifySeriesRole("MR", {}, "MP-RAGE post").role, "T1");
  EXPECT_EQ(classifySeriesRole("MR", {}, "AX FLAIR").role, "T2");
  EXPECT_EQ(classifySeriesRole("MR", {}, "t2_tse_tra").role, "T2");
  MrSequenceParameters protocolOnly;
  protocolOnly.protocolName = "T2W_SPACE";
  EXPECT_EQ(classifySeriesRole("MR", protocolOnly, "").role, "T2");
  EXPECT_EQ(classifySeriesRole("MR", {}, "T10 localizer").role, "");
  EXPECT_EQ(classifySeriesRole("MR", {}, "T1 vs T2 map").role, "");
  EXPECT_EQ(classifySeriesRole("MR", {}, "DWI b1000").role, "");
}

TEST(StudyImport, A_flat_archive_of_two_dates_becomes_a_study_with_the_right_series_per_role) {
  TempFolder archive, out;
  const auto uids = writeTwoTimePoints(archive.path());
  // Names, sizes, times, modes and contents (hard links into the study add a link count only).
  const std::string listing = "cd " + archive.path() + " && find . -printf '%p %s %T@ %m\\n' && md5sum *";
  const auto before = test::runCommand(listing).out;
  const StudyImportPlan plan = planStudyImport(archive.path(), {});
  writeImportedStudy(plan, out / "study");
  const StudyManifest m = readStudyManifest(out / "study");
  EXPECT_EQ(m.patientId, "P1");
  EXPECT_EQ(m.timePoints[0].date, "20240915"); // earliest first, whatever the file order
  EXPECT_EQ(m.timePoints[1].date, "20250310");
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) {
      const StudySeriesEntry& e = m.timePoints[std::size_t(t)].series[std::size_t(k)];
      EXPECT_EQ(e.uid, uids.at(m.timePoints[std::size_t(t)].date + "/" + seriesKindName(k))) << t << k;
      const DicomScanResult scan = scanDicom(e.folder);
      ASSERT_EQ(scan.series.size(), 1u);
      EXPECT_EQ(scan.series[0].seriesInstanceUid, e.uid);
      EXPECT_EQ(scan.series[0].slices.size(), 4u);
    }
  EXPECT_EQ(test::runCommand(listing).out, before); // source untouched
}

TEST(StudyImport, Two_T1_candidates_are_listed_and_a_role_option_settles_them) {
  TempFolder archive, out;
  const auto uids = writeTwoTimePoints(archive.path());
  const std::string post = writeSeries(archive.path(), {"MR", "sag 3D post", "20240915", 2000, 3, 900}, 20);
  const std::string text = test::inputErrorOf([&] { planStudyImport(archive.path(), {}); });
  EXPECT_NE(text.find("2 T1 candidates"), std::string::npos) << text;
  EXPECT_NE(text.find(post), std::string::npos) << text;
  EXPECT_NE(text.find(uids.at("20240915/T1")), std::string::npos) << text;
  EXPECT_NE(text.find("TR 2000 ms"), std::string::npos) << text;
  StudyImportOptions options;
  options.roles[uids.at("20240915/T1")] = "none";
  const StudyImportPlan plan = planStudyImport(archive.path(), options);
  EXPECT_EQ(plan.timePoints[0].series[SeriesT1]->series.seriesInstanceUid, post);
}

TEST(StudyImport, A_series_that_fits_no_role_or_a_missing_reference_T1_stops_the_import) {
  TempFolder archive;
  writeTwoTimePoints(archive.path());
  const std::string pd = writeSeries(archive.path(), {"MR", "ax pd", "20250310", 3000, 15}, 30);
  const std::string text = test::inputErrorOf([&] { planStudyImport(archive.path(), {}); });
  EXPECT_NE(text.find(pd), std::string::npos) << text;
  EXPECT_NE(text.find("fits no role"), std::string::npos) << text;
  StudyImportOptions options;
  options.roles[pd] = "none";
  EXPECT_NO_THROW(planStudyImport(archive.path(), options));

  TempFolder noT1;
  writeSeries(noT1.path(), {"MR", "b", "20240101", 5000, 100}, 2);
  writeSeries(noT1.path(), {"MR", "c", "20240601", 2000, 3, 900}, 3);
  const std::string missing = test::inputErrorOf([&] { planStudyImport(noT1.path(), {}); });
  EXPECT_NE(missing.find("20240101: no T1 series (the reference"), std::string::npos) << missing;
  options.roles = {{"1.2.826.0.1.3680043.10.2.77", "T1"}};
  EXPECT_NE(test::inputErrorOf([&] { planStudyImport(noT1.path(), options); }).find("no such series"), std::string::npos);
}

TEST(StudyImport, A_patient_without_PET_gets_a_study_whose_PET_series_are_absent) {
  TempFolder noPet, out;
  writeSeries(noPet.path(), {"MR", "a", "20240101", 2000, 3, 900}, 1);
  writeSeries(noPet.path(), {"MR", "b", "20240101", 5000, 100}, 2);
  writeSeries(noPet.path(), {"MR", "c", "20240601", 2000, 3, 900}, 3);
  const StudyImportPlan plan = planStudyImport(noPet.path(), {});
  EXPECT_EQ(plan.timePoints[0].series[SeriesPet], nullptr);
  EXPECT_EQ(plan.timePoints[1].series[SeriesT2], nullptr);
  const std::string notes = [&] {
    std::string all;
    for (const auto& n : plan.notes) all += n + "\n";
    return all;
  }();
  EXPECT_NE(notes.find("20240101: no PET series: absent"), std::string::npos) << notes;
  EXPECT_NE(notes.find("20240601: no T2 series: absent"), std::string::npos) << notes;
  writeImportedStudy(plan, out / "study");
  const StudyManifest m = readStudyManifest(out / "study");
  EXPECT_TRUE(m.timePoints[0].series[SeriesT1].present());
  EXPECT_TRUE(m.timePoints[0].series[SeriesT2].present());
  EXPECT_FALSE(m.timePoints[0].series[SeriesPet].present());
  EXPECT_TRUE(m.timePoints[1].series[SeriesT1].present());
  EXPECT_FALSE(m.timePoints[1].series[SeriesT2].present());
  EXPECT_FALSE(fs::exists(out / "study/tp1/PET"));
}

TEST(StudyImport, Study_dates_within_the_visit_window_are_one_time_point) {
  TempFolder archive;
  writeSeries(archive.path(), {"MR", "t1", "20240228", 2000, 3, 900}, 1);
  writeSeries(archive.path(), {"MR", "t2", "20240228", 5000, 100}, 2);
  writeSeries(archive.path(), {"PT", "pet", "20240302"}, 3); // 3 days later: 2024 is a leap year
  writeSeries(archive.path(), {"MR", "t1", "20240610", 2000, 3, 900}, 4);
  writeSeries(archive.path(), {"PT", "pet", "20240617"}, 5); // 7 days later: the window's edge
  const StudyImportPlan plan = planStudyImport(archive.path(), {});
  EXPECT_EQ(plan.timePoints[0].date, "20240228");
  EXPECT_EQ(plan.timePoints[0].dates, (std::vector<std::string>{"20240228", "20240302"}));
  ASSERT_NE(plan.timePoints[0].series[SeriesPet], nullptr);
  EXPECT_EQ(plan.timePoints[0].series[SeriesPet]->series.description, "pet");
  ASSERT_NE(plan.timePoints[1].series[SeriesPet], nullptr);
  StudyImportOptions options;
  options.visitWindowDays = 2; // the first PET is 3 days off: a visit of its own
  EXPECT_NE(test::inputErrorOf([&] { planStudyImport(archive.path(), options); }).find("4 visits"), std::string::npos);
  options.referenceDate = "20240302"; // any date of a visit names it
  options.visitWindowDays = 7;
  EXPECT_EQ(planStudyImport(archive.path(), options).timePoints[0].date, "20240228");
}

TEST(StudyImport, Several_patients_or_more_than_two_dates_need_a_choice) {
  TempFolder archive;
  writeTwoTimePoints(archive.path());
  SeriesSpec other{"MR", "x", "20240101", 2000, 3, 900};
  other.patientId = "P2";
  writeSeries(archive.path(), other, 40);
  const std::string text = test::inputErrorOf([&] { planStudyImport(archive.path(), {}); });
  EXPECT_NE(text.find("2 patients"), std::string::npos) << text;
  EXPECT_NE(text.find("P2"), std::string::npos) << text;
  StudyImportOptions options;
  options.patientId = "P1";
  EXPECT_EQ(planStudyImport(archive.path(), options).patientId, "P1");

  writeSeries(archive.path(), {"MR", "t1", "20260101", 2000, 3, 900}, 51);
  writeSeries(archive.path(), {"MR", "t2", "20260101", 5000, 100}, 52);
  writeSeries(archive.path(), {"PT", "pet", "20260101"}, 53);
  const std::string dates = test::inputErrorOf([&] { planStudyImport(archive.path(), options); });
  EXPECT_NE(dates.find("3 visits"), std::string::npos) << dates;
  options.referenceDate = "20250310";
  const StudyImportPlan plan = planStudyImport(archive.path(), options);
  EXPECT_EQ(plan.timePoints[0].date, "20250310");
  EXPECT_EQ(plan.timePoints[1].date, "20260101");
}

TEST(StudyImport, A_NIfTI_mask_must_lie_on_its_series_grid_and_is_copied_unchanged) {
  TempFolder archive, out;
  const auto uids = writeTwoTimePoints(archive.path());
  const StudyImportPlan plain = planStudyImport(archive.path(), {});
  const Geometry t2 = plain.timePoints[0].series[SeriesT2]->series.geometry;
  ImageU8 mask(t2);
  for (std::size_t n = 0; n < mask.voxels.size(); n += 3) mask.voxels[n] = 1;
  writeNifti(mask, archive / "t2mask.nii.gz");
  Geometry shifted = t2;
  shifted.origin.x += 5.0;
  writeNifti(ImageU8(shifted, 1), archive / "wrong.nii.gz");

  StudyImportOptions options;
  options.masks[uids.at("20240915/T2")] = archive / "wrong.nii.gz";
  EXPECT_NE(test::inputErrorOf([&] { planStudyImport(archive.path(), options); }).find("differs from its series"), std::string::npos);
  options.masks[uids.at("20240915/T2")] = archive / "t2mask.nii.gz";
  writeImportedStudy(planStudyImport(archive.path(), options), out / "study");
  const StudyManifest m = readStudyManifest(out / "study");
  ASSERT_FALSE(m.timePoints[0].series[SeriesT2].mask.empty());
  EXPECT_TRUE(m.timePoints[0].series[SeriesT1].mask.empty());
  EXPECT_EQ(readNiftiMask(m.timePoints[0].series[SeriesT2].mask).voxels, mask.voxels);
}

TEST(StudyImport, A_brain_mask_must_lie_on_the_reference_T1_grid_and_is_named_in_the_manifest) {
  TempFolder archive, out;
  writeTwoTimePoints(archive.path());
  const StudyImportPlan plain = planStudyImport(archive.path(), {});
  const Geometry t1 = plain.timePoints[0].series[SeriesT1]->series.geometry;
  ImageU8 brain(t1);
  for (std::size_t n = 0; n < brain.voxels.size(); n += 2) brain.voxels[n] = 1;
  writeNifti(brain, archive / "brain.nii.gz");
  Geometry shifted = t1;
  shifted.origin.z += 2.0;
  writeNifti(ImageU8(shifted, 1), archive / "shifted.nii.gz");
  StudyImportOptions options;
  {
    const std::string wrong = "shifted.nii.gz";
    options.brainMask = archive / wrong;
    const std::string error = test::inputErrorOf([&] { planStudyImport(archive.path(), options); });
    EXPECT_NE(error.find(wrong), std::string::npos) << error;
    EXPECT_NE(error.find("differs from the reference T1"), std::string::npos) << error;
  }
  EXPECT_TRUE(plain.brainMask.empty());
  options.brainMask = archive / "brain.nii.gz";
  writeImportedStudy(planStudyImport(archive.path(), options), out / "study");
  const StudyManifest m = readStudyManifest(out / "study");
  ASSERT_FALSE(m.brainMask.empty());
  EXPECT_EQ(readNiftiMask(m.brainMask).voxels, brain.voxels);
}

TEST(StudyImport, Importing_again_replaces_the_study_only_while_it_holds_nothing_but_its_own_files) {
  TempFolder archive, out;
  writeTwoTimePoints(archive.path());
  const StudyImportPlan plan = planStudyImport(archive.path(), {});
  writeImportedStudy(plan, out / "study");
  EXPECT_NO_THROW(writeImportedStudy(plan, out / "study"));
  std::ofstream(out / "study/tp1/report.docx") << "mine";
  EXPECT_THROW(writeImportedStudy(plan, out / "study"), InputError);
  EXPECT_TRUE(fs::exists(out / "study/tp1/report.docx"));
  fs::create_directories(out / "mine");
  std::ofstream(out / "mine/a.txt") << "mine";
  EXPECT_THROW(writeImportedStudy(plan, out / "mine"), InputError);
  EXPECT_TRUE(fs::exists(out / "mine/a.txt"));
}

namespace {

/// A DICOM SEG of `masks` (one segment each, labelled) on the grid of the scanned series `uid`.
void writeSegFor(const std::string& archive, const std::string& uid, const std::vector<std::pair<std::string, ImageU8>>& masks,
                 const std::string& file) {
  const DicomScanResult scan = scanDicom(archive);
  for (const DicomSeries& s : scan.series) {
    if (s.seriesInstanceUid != uid) continue;
    DicomSegDocument document = segDocumentFor(s);
    document.uidSeed = "import-test/seg/" + file;
    for (const auto& [label, mask] : masks) {
      document.segments.push_back(DicomSegSegment{label});
      addMaskFrames(document, int(document.segments.size()), mask, s);
    }
    writeDicomSeg(document, archive + "/" + file);
    return;
  }
  FAIL() << "no series " << uid;
}

/// Voxels of a box inside the 8x6x4 test grid.
ImageU8 boxMask(const Geometry& g, std::size_t i0, std::size_t i1) {
  ImageU8 mask(g, 0);
  for (std::size_t k = 1; k < 3; ++k)
    for (std::size_t j = 1; j < 5; ++j)
      for (std::size_t i = i0; i < i1; ++i) mask.at(i, j, k) = 1;
  return mask;
}

} // namespace

TEST(StudyImport, A_SEG_in_the_archive_becomes_the_mask_of_the_series_it_references) {
  TempFolder archive, out;
  const auto uids = writeTwoTimePoints(archive.path());
  const Geometry g = planStudyImport(archive.path(), {}).timePoints[0].series[SeriesT2]->series.geometry;
  const ImageU8 edema = boxMask(g, 2, 6);
  writeSegFor(archive.path(), uids.at("20240915/T2"), {{"edema", edema}}, "seg_t2.dcm");
  const StudyImportPlan plan = planStudyImport(archive.path(), {});
  writeImportedStudy(plan, out / "study");
  const StudyManifest m = readStudyManifest(out / "study");
  ASSERT_FALSE(m.timePoints[0].series[SeriesT2].mask.empty());
  EXPECT_EQ(readNiftiMask(m.timePoints[0].series[SeriesT2].mask).voxels, edema.voxels);
  EXPECT_TRUE(m.timePoints[0].series[SeriesT1].mask.empty());
  EXPECT_TRUE(m.timePoints[1].series[SeriesT2].mask.empty());
}

TEST(StudyImport, Several_segments_need_a_choice_and_a_SEG_of_a_missing_series_is_an_error) {
  TempFolder archive, out;
  const auto uids = writeTwoTimePoints(archive.path());
  const Geometry g = planStudyImport(archive.path(), {}).timePoints[1].series[SeriesT1]->series.geometry;
  const ImageU8 core = boxMask(g, 1, 3), rim = boxMask(g, 4, 7);
  writeSegFor(archive.path(), uids.at("20250310/T1"), {{"core", core}, {"rim", rim}}, "seg_t1.dcm");
  const std::string text = test::inputErrorOf([&] { planStudyImport(archive.path(), {}); });
  EXPECT_NE(text.find("--segment " + uids.at("20250310/T1")), std::string::npos) << text;
  EXPECT_NE(text.find("rim"), std::string::npos) << text;
  StudyImportOptions options;
  options.segments[uids.at("20250310/T1")] = "rim";
  writeImportedStudy(planStudyImport(archive.path(), options), out / "study");
  EXPECT_EQ(readNiftiMask(readStudyManifest(out / "study").timePoints[1].series[SeriesT1].mask).voxels, rim.voxels);

  // The same SEG, but the series it segments was not exported with it.
  TempFolder partial;
  for (const auto& entry : fs::directory_iterator(archive.path()))
    if (entry.path().filename().string().rfind("S1_", 0) != 0) fs::copy_file(entry.path(), partial / entry.path().filename().string());
  writeSeries(partial.path(), {"MR", "other T1", "20250310", 2000, 3, 900}, 60);
  const std::string missing = test::inputErrorOf([&] { planStudyImport(partial.path(), {}); });
  EXPECT_NE(missing.find("seg_t1.dcm"), std::string::npos) << missing;
  EXPECT_NE(missing.find("not in"), std::string::npos) << missing;
}
