// Writes the sample-study part of the seed corpus into OUT/{dicom,json,seg}: one file of each
// of four series (T1, T2, PET of both time points), study.json and truth.json, and the sample
// study's SEG export (its reference tumor index as the regions of time point 1 on the baseline
// T1, as `tumorvis seg export --regions` writes it). The sample generator runs ITK's smoothing
// and morphology filters; under UBSan one ITK 5.2 header needs the ignore list of
// cmake/ubsan-itk-ignorelist.txt (the fuzz build passes it).
#include "Core/Error.h"
#include "IO/DicomSegWriter.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/NiftiIO.h"
#include "IO/TumorIndexSeg.h"
#include "SampleStudyGenerator.h"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace tv;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: tv_fuzz_sample_seeds OUT CH2.nii.gz\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* d : {"dicom", "json", "seg", "tmp"}) fs::create_directories(out / d);
  const fs::path study = out / "tmp" / "study";
  sample::generateSampleStudy(study.string(), {argv[2]});
  for (const char* series : {"tp1/T1", "tp1/T2", "tp1/PET", "tp2/PET"}) {
    for (const auto& e : fs::directory_iterator(study / series)) {
      fs::copy_file(e.path(), out / "dicom" / (std::string(series).replace(3, 1, "-") + ".dcm"));
      break; // one file per series: the fuzzer mutates one file at a time
    }
  }
  const DicomSeries t1 = scanDicom((study / "tp1/T1").string()).series.at(0);
  const std::string indexPath = (study / "truth/index_reference.nii.gz").string();
  writeDicomSeg(tumorIndexSegDocument(readNiftiMask(indexPath), indexPath, t1, 1, true),
                (out / "seg" / "sample-regions.dcm").string());
  fs::copy_file(study / "study.json", out / "json" / "study.json");
  fs::copy_file(study / "truth.json", out / "json" / "truth.json");
  fs::remove_all(out / "tmp");
  return 0;
}
