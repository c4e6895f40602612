// libFuzzer target: the JSON parsers — a transfer function, and a study manifest
// (study.json in a folder of its own, as readStudyManifest takes a folder).
#include "FuzzInput.h"

#include "Core/Error.h"
#include "IO/StudyManifest.h"
#include "Rendering/TransferFunction.h"

#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tv::TransferFunction::fromJson(text, "fuzz.json");
  } catch (const tv::InputError&) {
  }
  static const std::string folder = tv::fuzz::scratchFolder() + "/tv-fuzz-study-" + std::to_string(getpid());
  std::filesystem::create_directories(folder);
  std::filesystem::rename(tv::fuzz::writeInput(data, size, ""), folder + "/study.json");
  try {
    tv::readStudyManifest(folder);
  } catch (const tv::InputError&) {
  }
  return 0;
}
