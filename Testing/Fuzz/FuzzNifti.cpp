// libFuzzer target: one file through the NIfTI reader (header check, ITK's reader), as
// .nii.gz when the input starts with the gzip magic, else as .nii.
#include "FuzzInput.h"

#include "Core/Error.h"
#include "IO/NiftiIO.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  tv::fuzz::limitMemory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool gzip = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  const std::string path = tv::fuzz::writeInput(data, size, gzip ? ".nii.gz" : ".nii");
  try {
    tv::readNiftiGeometry(path);
    tv::readNiftiFloat(path);
  } catch (const tv::InputError&) {
  }
  return 0;
}
