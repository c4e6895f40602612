#include "SampleStudyCache.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace tv::test {

bool copyCachedSampleStudy(const std::string& folder) {
  const char* cache = std::getenv("TUMORVIS_TEST_SAMPLE_STUDY");
  if (!cache || !*cache) return false;
  if (!fs::is_regular_file(fs::path(cache) / "study.json"))
    throw std::runtime_error(std::string("TUMORVIS_TEST_SAMPLE_STUDY=") + cache + " holds no sample study");
  fs::copy(cache, folder, fs::copy_options::recursive);
  return true;
}

} // namespace tv::test
