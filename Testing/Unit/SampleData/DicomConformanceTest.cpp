// What Tumorvis writes as DICOM against the standard: David Clunie's validator dciodvfy
// (Debian's dicom3tools) must report no error, and the MR sequence parameters an importer
// classifies by must be the ones the sample study's design states.
#include "Fixtures/SampleStudyFixture.h"
#include "Fixtures/TestFixtures.h"

#include "IO/DicomAttributes.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/NiftiIO.h"
#include "IO/SeriesRole.h"
#include "SampleStudyDesign.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using namespace tv;

namespace {

/// The lines of dciodvfy's report on `file` that start with "Error".
std::vector<std::string> validatorErrors(const std::string& file) {
  const test::CommandResult r = test::runCommand("dciodvfy '" + file + "'");
  std::vector<std::string> errors;
  std::istringstream lines(r.out + r.err);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("Error", 0) == 0) errors.push_back(line);
  // 127: the shell found no dciodvfy (scripts/install-deps.sh installs dicom3tools).
  if (r.status == 127) errors.push_back("dciodvfy not found: " + r.err);
  return errors;
}

std::string listed(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += "\n  " + l;
  return out;
}

std::string firstFileOf(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files.empty() ? std::string() : files.front().string();
}

DcmFileFormat loadFile(const std::string& path) {
  DcmFileFormat file;
  EXPECT_TRUE(file.loadFile(path.c_str()).good()) << path;
  return file;
}

class SampleDicom : public test::SampleStudyFixture {
protected:
  static fs::path series(const char* timePoint, const char* name) { return fs::path(root()) / timePoint / name; }
};

} // namespace

TEST_F(SampleDicom, Every_sample_series_validates_without_error_under_dciodvfy) {
  for (const char* tp : {"tp1", "tp2"})
    for (const char* name : {"T1", "T2", "PET"}) {
      const std::string file = firstFileOf(series(tp, name));
      ASSERT_FALSE(file.empty()) << tp << " " << name;
      const std::vector<std::string> errors = validatorErrors(file);
      EXPECT_TRUE(errors.empty()) << file << ":" << listed(errors);
    }
}

TEST_F(SampleDicom, The_MR_series_carry_the_design_sequence_parameters_and_classify_by_them_alone) {
  const sample::SampleStudyDesign design = sample::makeSampleStudyDesign(readNiftiGeometry(TUMORVIS_CH2_PATH));
  for (int tp = 0; tp < 2; ++tp)
    for (int s : {sample::MaskT1, sample::MaskT2}) {
      const sample::SeriesDesign& d = design.timePoints[std::size_t(tp)].series[std::size_t(s)];
      const std::string where = d.name + " tp" + std::to_string(tp + 1);
      DcmFileFormat file = loadFile(firstFileOf(series(tp == 0 ? "tp1" : "tp2", d.name.c_str())));
      DcmDataset& ds = *file.getDataset();
      EXPECT_EQ(dicom::getString(ds, DCM_ScanningSequence), d.mr.scanningSequence) << where;
      EXPECT_EQ(dicom::getString(ds, DCM_SequenceVariant), d.mr.sequenceVariant) << where;
      EXPECT_EQ(dicom::getString(ds, DCM_MRAcquisitionType), d.mr.acquisitionType) << where;
      EXPECT_EQ(dicom::getDouble(ds, DCM_RepetitionTime), d.mr.repetitionTimeMs) << where;
      EXPECT_EQ(dicom::getDouble(ds, DCM_EchoTime), d.mr.echoTimeMs) << where;
      EXPECT_EQ(dicom::getDouble(ds, DCM_FlipAngle), d.mr.flipAngleDeg) << where;
      const bool inversion = d.mr.scanningSequence.find("IR") != std::string::npos;
      EXPECT_EQ(dicom::getDouble(ds, DCM_InversionTime), inversion ? std::optional(d.mr.inversionTimeMs) : std::nullopt)
          << where;
      EXPECT_EQ(dicom::getString(ds, DCM_ContrastBolusAgent), d.mr.contrastAgent) << where;
      // Without a description, the parameters read back must decide the role on their own.
      MrSequenceParameters read;
      read.repetitionTimeMs = dicom::getDouble(ds, DCM_RepetitionTime);
      read.echoTimeMs = dicom::getDouble(ds, DCM_EchoTime);
      read.inversionTimeMs = dicom::getDouble(ds, DCM_InversionTime);
      read.scanningSequence = dicom::getString(ds, DCM_ScanningSequence);
      EXPECT_EQ(classifySeriesRole("MR", read, "").role, sample::maskName(s)) << where;
    }
  // The design itself must separate the two weightings the way radiologists do: T1 with a
  // short TR and TE (an inversion-prepared gradient echo), T2 with a long TR and TE.
  const MrAcquisition& t1 = design.timePoints[0].series[sample::MaskT1].mr;
  const MrAcquisition& t2 = design.timePoints[0].series[sample::MaskT2].mr;
  EXPECT_LT(t1.echoTimeMs, 10.0);
  EXPECT_GT(t1.inversionTimeMs, 0.0);
  EXPECT_GT(t2.repetitionTimeMs, 2000.0);
  EXPECT_GT(t2.echoTimeMs, 80.0);
}

TEST(DicomConformance, PET_decay_factor_is_the_mean_decay_over_the_frame_at_the_frame_reference_time) {
  test::TempFolder folder;
  DicomWriteOptions o;
  o.modality = "PT";
  o.sopClassUid = "1.2.840.10008.5.1.4.1.1.128";
  o.pet.halfLifeSeconds = 6586.2;
  o.pet.frameDurationSeconds = 1200;
  writeDicomSeries(ImageF(test::makeGeometry(2, 2, 2), 1.0f), folder.path(), o);
  DcmFileFormat file = loadFile(firstFileOf(folder.path()));
  DcmDataset& ds = *file.getDataset();
  const double lambda = std::log(2.0) / 6586.2;
  EXPECT_EQ(dicom::getInt(ds, DCM_ActualFrameDuration), 1200000); // IS, in ms
  // Mean activity over the frame relative to the activity at its start: the integral of
  // exp(-lambda t) over [0, T], divided by T.
  const double meanDecay = (1.0 - std::exp(-lambda * 1200)) / (lambda * 1200);
  EXPECT_NEAR(dicom::getDouble(ds, DCM_DecayFactor).value_or(0), 1.0 / meanDecay, 1e-8);
  const double referenceSeconds = dicom::getDouble(ds, DCM_FrameReferenceTime).value_or(0) / 1000.0;
  EXPECT_NEAR(std::exp(-lambda * referenceSeconds), meanDecay, 1e-8);
  EXPECT_GT(referenceSeconds, 0.0);
  EXPECT_LT(referenceSeconds, 600.0); // activity falls: the mean comes before mid-frame
}

TEST(DicomConformance, A_synthetic_series_written_with_default_options_validates_without_error) {
  const Geometry g = test::makeGeometry(6, 5, 3, {0.8, 0.8, 2.5}, {-10, 4, 7}, test::rotation(15, {1, 0, 0}));
  const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i + 10 * j + 100 * k); });
  for (const char* modality : {"MR", "PT"}) {
    test::TempFolder folder;
    DicomWriteOptions o;
    o.modality = modality;
    if (o.modality == "PT") {
      o.sopClassUid = "1.2.840.10008.5.1.4.1.1.128";
      o.rescale = DicomWriteOptions::Rescale::PerSlice;
    }
    writeDicomSeries(image, folder.path(), o);
    for (const auto& e : fs::directory_iterator(folder.path())) {
      const std::vector<std::string> errors = validatorErrors(e.path().string());
      EXPECT_TRUE(errors.empty()) << modality << " " << e.path() << ":" << listed(errors);
    }
  }
}
