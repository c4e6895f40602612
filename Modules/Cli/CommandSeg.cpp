// tumorvis seg import | export: DICOM SEG (and RTSTRUCT) in, DICOM SEG out. `tumorvis seg
// import --help` and `tumorvis seg export --help` list the options (declared below).
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/NiftiIO.h"
#include "IO/Segmentation.h"
#include "IO/TumorIndexSeg.h"

#include <cstdio>

namespace tv::cli {

namespace {

/// The series of SERIES_DIR a segmentation belongs to: the one it references, else the only one
/// in its frame of reference, else the only one.
DicomSeries pickReference(const std::string& folder, const SegmentationObject* object, ProgressReporter& progress) {
  DicomScanResult scan = scanDicom(folder, progress);
  if (scan.series.empty()) throw InputError(folder, "holds no image series");
  if (object) {
    for (const auto& uid : object->referencedSeriesUids)
      for (auto& s : scan.series)
        if (s.seriesInstanceUid == uid) return std::move(s);
    if (object->referencedSeriesUids.empty() && !object->frameOfReferenceUid.empty()) {
      std::vector<DicomSeries*> sameFrame;
      for (auto& s : scan.series)
        if (s.frameOfReferenceUid == object->frameOfReferenceUid) sameFrame.push_back(&s);
      if (sameFrame.size() == 1) return std::move(*sameFrame.front());
    }
  }
  if (scan.series.size() == 1) return std::move(scan.series.front());
  std::string uids;
  for (const auto& s : scan.series) uids += (uids.empty() ? "" : ", ") + s.seriesInstanceUid + " (" + s.description + ")";
  throw InputError(folder, std::to_string(scan.series.size()) + " series and none is the referenced one (" + uids + ")");
}

struct SegImportOptions {
  std::string input, reference, output, segment;
};

void declareImport(CLI::App& command, SegImportOptions& o) {
  addPositional(command, "SEG_OR_RTSTRUCT", o.input, "a DICOM SEG or RTSTRUCT file");
  addText(command, "--reference", "SERIES_DIR", o.reference, "a folder with the series it references (picked by UID, else the only one)")
      ->required();
  addText(command, "--segment", "N|LABEL", o.segment, "the segment (or ROI) by number or label, needed when there are several");
  addText(command, "-o", "MASK.nii.gz", o.output, "the 0/1 mask on the series' grid")->required();
}

int runImport(const SegImportOptions& o) {
  const std::string& input = o.input;
  const std::string& reference = o.reference;
  const std::string& output = o.output;
  if (!isNiftiPath(output)) throw InputError(output, "output must end in .nii or .nii.gz");
  checkOutputFile(output);
  const auto object = inspectSegmentation(input);
  if (!object) throw InputError(input, "not a DICOM SEG or RTSTRUCT object");
  const int segment = selectSegment(*object, o.segment);
  TerminalProgress progress;
  const DicomSeries series = pickReference(reference, &*object, progress);
  std::vector<std::string> warnings;
  const ImageU8 mask = readSegmentationMask(*object, segment, series, &warnings);
  writeNifti(mask, output);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::size_t voxels = 0;
  for (auto v : mask.voxels) voxels += v;
  std::printf("%s segment %d -> %s (%zu voxels)\n", object->kind.c_str(), segment, output.c_str(), voxels);
  return 0;
}

struct SegExportOptions {
  std::string input, reference, output;
  int timePoint = 1;
  bool regions = false;
};

void declareExport(CLI::App& command, SegExportOptions& o) {
  addPositional(command, "INDEX", o.input, "a tumor index (NIfTI) on the reference series' grid");
  addText(command, "--reference", "SERIES_DIR", o.reference, "the reference (baseline T1) series")->required();
  addInteger(command, "--timepoint", "1|2", o.timePoint, 1, 2, "the time point exported");
  addFlag(command, "--regions", o.regions, "the seven exclusive overlap regions instead of one segment per mask");
  addText(command, "-o", "SEG.dcm", o.output, "the BINARY DICOM Segmentation")->required();
}

int runExport(const SegExportOptions& o) {
  const std::string& input = o.input;
  const std::string& reference = o.reference;
  const std::string& output = o.output;
  checkOutputFile(output);
  const int timePoint = o.timePoint;
  const ImageU8 index = readNiftiMask(input);
  TerminalProgress progress;
  const DicomSeries series = pickReference(reference, nullptr, progress);
  const DicomSegDocument document = tumorIndexSegDocument(index, input, series, timePoint, o.regions);
  writeDicomSeg(document, output);
  std::string labels;
  for (const auto& s : document.segments) labels += (labels.empty() ? "" : ", ") + s.label;
  std::printf("%s: %zu segments (%s), %zu frames, referencing series %s\n", output.c_str(), document.segments.size(),
              labels.c_str(), document.frames.size(), series.seriesInstanceUid.c_str());
  return 0;
}

} // namespace

void addSegCommands(CommandTable& table) {
  CLI::App& seg = table.group(table.top(), "seg", "DICOM Segmentation objects in and out");
  table.add(seg, "import", "one segment of a DICOM SEG (or one ROI of an RTSTRUCT) as a 0/1 mask on the referenced series' grid",
            declareImport, runImport);
  table.add(seg, "export", "a time point of a tumor index as a BINARY DICOM Segmentation on the reference series' grid",
            declareExport, runExport);
}

} // namespace tv::cli
