#pragma once
/// A GoogleTest fixture whose suite generates the sample study once into a temporary
/// folder (CTest runs every test in its own process, so once per test there). Only for
/// test executables that link tv_sampledata.
#include "Fixtures/TestFixtures.h"
#include "SampleStudyGenerator.h"

#include <gtest/gtest.h>

#include <string>

namespace tv::test {

class SampleStudyFixture : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    folder_ = new TempFolder();
    sample::generateSampleStudy(*folder_ / "study", {TUMORVIS_CH2_PATH});
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::string root() { return *folder_ / "study"; }

private:
  static inline TempFolder* folder_ = nullptr;
};

} // namespace tv::test
