// Registration on the sample study recovers the true transforms; impossible registrations
// fail loudly instead of reporting a transform.
#include "Fixtures/TestFixtures.h"

#include "Bench/RegistrationBench.h"
#include "Core/Error.h"
#include "IO/StudyManifest.h"
#include "IO/VolumeSource.h"
#include "Registration/RigidRegistration.h"
#include "Fixtures/SampleStudyFixture.h"

#include <gtest/gtest.h>

using namespace tv;

TEST(RigidRegistration, Every_sample_series_is_recovered_to_a_fraction_of_its_voxel) {
  test::TempFolder folder;
  test::writeSampleStudy(folder / "study");
  const StudyManifest study = readStudyManifest(folder / "study");
  const ImageF reference = loadVolume(describeVolumes(study.timePoints[0].series[SeriesT1].folder), "");
  const auto brain = bench::brainPoints(TUMORVIS_CH2BET_PATH, 3);
  ASSERT_GT(brain.size(), 10000u);
  int registered = 0;
  for (const bench::RegistrationCase& c : bench::registrationCases(folder / "study")) {
#if defined(__SANITIZE_ADDRESS__)
    // Under the sanitizers (ITK's metric loops are several times slower) one MR and the PET
    // case, with the same settings and bounds; the other three are the same code on other data.
    if (c.timePoint + " " + c.series != "tp2 T1" && c.timePoint + " " + c.series != "tp1 PET") continue;
#endif
    RigidRegistrationSettings settings;
    if (c.series == "PET") settings.fixedResolutionMatchingMm = 4.0;
    const bench::RegistrationRow row = bench::runTumorvisCase(c, reference, brain, settings);
    ++registered;
    std::cout << c.timePoint << " " << c.series << ": TRE mean " << row.treMeanMm << " mm, max " << row.treMaxMm
              << " mm, " << row.seconds << " s\n";
    // A tenth of a voxel for MR (1 mm in plane); half a voxel for 2 mm PET.
    EXPECT_LT(row.treMeanMm, c.series == "PET" ? 1.0 : 0.1) << c.timePoint << " " << c.series;
  }
  EXPECT_GE(registered, 2);
}

TEST(RigidRegistration, Images_that_do_not_overlap_in_space_are_refused) {
  const Geometry a = test::makeGeometry(20, 20, 20);
  const Geometry b = test::makeGeometry(20, 20, 20, glm::dvec3(1), glm::dvec3(500, 0, 0));
  auto blob = [](std::size_t i, std::size_t j, std::size_t k) { return float((i * j + k) % 7); };
  try {
    registerRigid(test::makeVolume(a, blob), test::makeVolume(b, blob));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not overlap"), std::string::npos) << e.what();
  }
}

TEST(RigidRegistration, A_constant_moving_image_gives_no_transform) {
  const Geometry g = test::makeGeometry(24, 24, 24);
  const ImageF fixed = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    return float((i / 4 + j / 4 + k / 4) % 3) * 100.0f;
  });
  EXPECT_THROW(registerRigid(fixed, ImageF(g, 5.0f)), InputError);
}

TEST(RigidRegistration, A_cancelled_registration_throws_Cancelled) {
  const Geometry g = test::makeGeometry(24, 24, 24);
  const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i + 2 * j + 3 * k); });
  test::CancelAfter cancel;
  EXPECT_THROW(registerRigid(image, image, {}, cancel), Cancelled);
}
