#pragma once
/// The sample study once for a whole test run instead of once per test process.
#include <string>

namespace tv::test {

/// When $TUMORVIS_TEST_SAMPLE_STUDY names a generated sample study (seed 0; the sanitized
/// build's CTest fixture SampleStudy_generated_once generates it and sets the variable for the
/// suites that start from it), copies it to `folder` and returns true; otherwise returns false
/// and the caller generates the study itself. Throws when the variable names no study.
bool copyCachedSampleStudy(const std::string& folder);

} // namespace tv::test
