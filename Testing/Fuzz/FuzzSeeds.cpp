// Writes the seed corpus of the fuzz targets into OUT/{dicom,nifti,json}: small series in
// every encoding the writer has, single files of the sample study, NIfTI images of each
// stored type, the transfer-function presets and the sample study's JSON files.
#include "Core/Error.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/NiftiIO.h"
#include "SampleStudyGenerator.h"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace tv;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: tv_fuzz_seeds OUT CH2.nii.gz\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* d : {"dicom", "nifti", "json"}) fs::create_directories(out / d);
  Geometry g;
  g.size = {6, 5, 3};
  g.spacing = glm::dvec3(0.9, 1.1, 2.0);
  g.origin = glm::dvec3(-3, 4, 10);
  ImageF ramp(g, 0.f);
  for (std::size_t n = 0; n < ramp.voxels.size(); ++n) ramp.voxels[n] = float(n % 17) * 3.f - 20.f;
  using E = DicomWriteOptions::Encoding;
  int n = 0;
  for (E encoding : {E::LittleEndianExplicit, E::BigEndianExplicit, E::LittleEndianImplicit, E::RleLossless, E::JpegLossless})
    for (bool multiFrame : {false, true}) {
      DicomWriteOptions o;
      o.encoding = encoding;
      o.multiFrame = multiFrame;
      o.rescale = multiFrame ? DicomWriteOptions::Rescale::PerSlice : DicomWriteOptions::Rescale::Identity;
      const fs::path folder = out / "tmp" / std::to_string(n);
      writeDicomSeries(ramp, folder.string(), o);
      for (const auto& e : fs::directory_iterator(folder)) {
        fs::copy_file(e.path(), out / "dicom" / ("series" + std::to_string(n) + "-" + e.path().filename().string()));
        break; // one file per series: the fuzzer mutates one file at a time
      }
      ++n;
    }
  const fs::path study = out / "tmp" / "study";
  sample::generateSampleStudy(study.string(), {argv[2]});
  for (const char* series : {"tp1/T1", "tp1/T2", "tp1/PET", "tp2/PET"}) {
    for (const auto& e : fs::directory_iterator(study / series)) {
      fs::copy_file(e.path(), out / "dicom" / (std::string(series).replace(3, 1, "-") + ".dcm"));
      break;
    }
  }
  fs::copy_file(study / "study.json", out / "json" / "study.json");
  fs::copy_file(study / "truth.json", out / "json" / "truth.json");
  for (const auto& e : fs::directory_iterator(fs::path(TUMORVIS_RESOURCES_DIR) / "TransferFunctions"))
    fs::copy_file(e.path(), out / "json" / e.path().filename());
  writeNifti(ramp, (out / "nifti" / "float.nii").string());
  writeNifti(ramp, (out / "nifti" / "float.nii.gz").string());
  NiftiWriteOptions compact;
  compact.compactIntegers = true;
  writeNifti(ramp, (out / "nifti" / "int16.nii").string(), compact);
  ImageU8 mask(g, 0);
  mask.voxels[7] = mask.voxels[8] = 1;
  writeNifti(mask, (out / "nifti" / "mask.nii").string());
  fs::remove_all(out / "tmp");
  return 0;
}
