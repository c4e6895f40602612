// tumorvis seg import SEG.dcm --reference SERIES_DIR [--segment N|LABEL] -o MASK.nii.gz
// tumorvis seg export INDEX.nii.gz --reference SERIES_DIR [--timepoint 1|2] [--regions] -o SEG.dcm
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/NiftiIO.h"
#include "IO/Segmentation.h"
#include "IO/TumorIndexSeg.h"

#include <cstdio>

namespace tv::cli {

namespace {

/// The series of SERIES_DIR a segmentation belongs to: the one it references, else the only one.
DicomSeries pickReference(const std::string& folder, const std::vector<std::string>& referencedUids,
                          ProgressReporter& progress) {
  DicomScanResult scan = scanDicom(folder, progress);
  if (scan.series.empty()) throw InputError(folder, "holds no image series");
  for (const auto& uid : referencedUids)
    for (auto& s : scan.series)
      if (s.seriesInstanceUid == uid) return std::move(s);
  if (scan.series.size() == 1) return std::move(scan.series.front());
  std::string uids;
  for (const auto& s : scan.series) uids += (uids.empty() ? "" : ", ") + s.seriesInstanceUid + " (" + s.description + ")";
  throw InputError(folder, std::to_string(scan.series.size()) + " series and none is the referenced one (" + uids + ")");
}

int runSegImport(const Arguments& args) {
  if (args.positional().size() != 2) throw UsageError{"seg import takes one SEG.dcm or RTSTRUCT file"};
  const std::string input = args.positional()[1];
  const auto reference = args.value("--reference");
  const auto output = args.value("-o");
  if (!reference) throw UsageError{"seg import needs --reference SERIES_DIR"};
  if (!output) throw UsageError{"seg import needs -o MASK.nii.gz"};
  if (!isNiftiPath(*output)) throw InputError(*output, "output must end in .nii or .nii.gz");
  const auto object = inspectSegmentation(input);
  if (!object) throw InputError(input, "not a DICOM SEG or RTSTRUCT object");
  const int segment = selectSegment(*object, args.value("--segment").value_or(""));
  TerminalProgress progress;
  const DicomSeries series = pickReference(*reference, object->referencedSeriesUids, progress);
  std::vector<std::string> warnings;
  const ImageU8 mask = readSegmentationMask(*object, segment, series, &warnings);
  writeNifti(mask, *output);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::size_t voxels = 0;
  for (auto v : mask.voxels) voxels += v;
  std::printf("%s segment %d -> %s (%zu voxels)\n", object->kind.c_str(), segment, output->c_str(), voxels);
  return 0;
}

int runSegExport(const Arguments& args) {
  if (args.positional().size() != 2) throw UsageError{"seg export takes one INDEX.nii.gz"};
  const std::string input = args.positional()[1];
  const auto reference = args.value("--reference");
  const auto output = args.value("-o");
  if (!reference) throw UsageError{"seg export needs --reference SERIES_DIR (the baseline T1 series)"};
  if (!output) throw UsageError{"seg export needs -o SEG.dcm"};
  int timePoint = 1;
  if (const auto t = args.value("--timepoint")) {
    if (*t != "1" && *t != "2") throw UsageError{"--timepoint takes 1 or 2, not '" + *t + "'"};
    timePoint = *t == "1" ? 1 : 2;
  }
  const ImageU8 index = readNiftiMask(input);
  TerminalProgress progress;
  const DicomSeries series = pickReference(*reference, {}, progress);
  const DicomSegDocument document = tumorIndexSegDocument(index, input, series, timePoint, args.flag("--regions"));
  writeDicomSeg(document, *output);
  std::string labels;
  for (const auto& s : document.segments) labels += (labels.empty() ? "" : ", ") + s.label;
  std::printf("%s: %zu segments (%s), %zu frames, referencing series %s\n", output->c_str(), document.segments.size(),
              labels.c_str(), document.frames.size(), series.seriesInstanceUid.c_str());
  return 0;
}

} // namespace

int runSeg(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"-o", "--reference", "--segment", "--timepoint"}, {"--regions"});
  const std::string action = args.positional().empty() ? "" : args.positional().front();
  if (action == "import") {
    if (args.flag("--regions") || args.value("--timepoint")) throw UsageError{"seg import takes no --regions/--timepoint"};
    return runSegImport(args);
  }
  if (action == "export") {
    if (args.value("--segment")) throw UsageError{"seg export takes no --segment"};
    return runSegExport(args);
  }
  throw UsageError{"seg takes import or export"};
}

} // namespace tv::cli
