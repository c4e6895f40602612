// SUV body weight: SUV = C * weight[g] / (dose[Bq] * 2^(-t / T_half)).
#include "IO/PetSuv.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {
PetAttributes qibaCompliant() {
  PetAttributes p;
  p.units = "BQML";
  p.decayCorrection = "START";
  p.correctedImage = "ATTN\\DECY";
  p.injectedDoseBq = 370e6;
  p.halfLifeSeconds = 6586.2;
  p.injectionTime = "100000";
  p.patientWeightKg = 80;
  p.seriesDate = "20260301";
  p.seriesTime = "110000";
  p.earliestAcquisitionDate = "20260301";
  p.earliestAcquisitionTime = "110000";
  return p;
}
} // namespace

TEST(PetSuv, Body_weight_SUV_follows_the_decay_of_the_dose_to_the_scan_start) {
  const SuvConversion s = computeSuvBodyWeight(qibaCompliant());
  ASSERT_TRUE(s.available) << s.reason;
  const double expected = 80000.0 / (370e6 * std::pow(2.0, -3600.0 / 6586.2));
  EXPECT_NEAR(s.factor, expected, expected * 1e-12);
  EXPECT_EQ(s.units, "SUVbw");
}

TEST(PetSuv, Decay_corrected_to_administration_needs_no_decay_factor) {
  PetAttributes p = qibaCompliant();
  p.decayCorrection = "ADMIN";
  EXPECT_NEAR(computeSuvBodyWeight(p).factor, 80000.0 / 370e6, 1e-15);
}

TEST(PetSuv, A_series_time_after_the_first_acquisition_falls_back_to_the_acquisition) {
  PetAttributes p = qibaCompliant();
  p.seriesTime = "123000"; // rewritten by post-processing
  const SuvConversion s = computeSuvBodyWeight(p);
  EXPECT_NEAR(s.factor, 80000.0 / (370e6 * std::pow(2.0, -3600.0 / 6586.2)), 1e-12);
}

TEST(PetSuv, Missing_or_wrong_tags_keep_BQML_and_say_why) {
  struct Case {
    void (*spoil)(PetAttributes&);
    const char* reason;
  };
  const Case cases[] = {
      {[](PetAttributes& p) { p.units = "CNTS"; }, "Units"},
      {[](PetAttributes& p) { p.patientWeightKg = 0; }, "PatientWeight"},
      {[](PetAttributes& p) { p.injectedDoseBq = 0; }, "RadionuclideTotalDose"},
      {[](PetAttributes& p) { p.correctedImage = "ATTN"; }, "DECY"},
      {[](PetAttributes& p) { p.injectionTime = "120000"; }, "after the scan start"},
      {[](PetAttributes& p) { p.injectionTime.clear(); }, "RadiopharmaceuticalStartTime"},
  };
  for (const Case& c : cases) {
    PetAttributes p = qibaCompliant();
    c.spoil(p);
    const SuvConversion s = computeSuvBodyWeight(p);
    EXPECT_FALSE(s.available);
    EXPECT_EQ(s.factor, 1.0);
    EXPECT_NE(s.reason.find(c.reason), std::string::npos) << s.reason;
  }
}
