#pragma once
/// A GoogleTest fixture whose suite writes the sample study once into a temporary
/// folder (CTest runs every test in its own process, so once per test there). Only for
/// test executables that link tv_sampledata.
#include "Fixtures/SampleStudyCache.h"
#include "Fixtures/TestFixtures.h"
#include "SampleStudyGenerator.h"

#include <gtest/gtest.h>

#include <string>

namespace tv::test {

/// The sample study (seed 0) in `folder`: a copy of the run's cached one when there is one
/// (copyCachedSampleStudy), else generated here.
inline void writeSampleStudy(const std::string& folder) {
  if (!copyCachedSampleStudy(folder)) sample::generateSampleStudy(folder, {TUMORVIS_CH2_PATH});
}

class SampleStudyFixture : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    folder_ = new TempFolder();
    writeSampleStudy(*folder_ / "study");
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
