// libFuzzer target: one file through the DICOM series scanner and the volume reader.
// Bad input must end in tv::InputError; anything else (a crash, a sanitizer report, another
// exception, a hang) is a finding.
#include "FuzzInput.h"

#include "Core/Error.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomVolumeReader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  tv::fuzz::limitMemory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tv::fuzz::writeInput(data, size, ".dcm");
  try {
    const tv::DicomScanResult scan = tv::scanDicom(path);
    for (const tv::DicomSeries& series : scan.series) tv::readDicomVolume(series);
  } catch (const tv::InputError&) {
  }
  return 0;
}
