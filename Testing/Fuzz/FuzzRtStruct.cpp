// libFuzzer target: one file through the RT Structure Set reader (inspectSegmentation, then
// each ROI rasterised on a small reference series; see FuzzSegmentation.h).
#include "FuzzSegmentation.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  tv::fuzz::limitMemory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tv::fuzz::runSegmentationInput(data, size, "RTSTRUCT");
  return 0;
}
