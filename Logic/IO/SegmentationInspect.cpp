// inspectSegmentation, selectSegment and the dispatch of readSegmentationMask by kind.
#include "IO/Segmentation.h"

#include "Core/Error.h"
#include "IO/DicomAttributes.h"
#include "IO/DicomCodecs.h"
#include "IO/DicomSegReader.h"
#include "IO/RtStructReader.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <algorithm>
#include <cctype>
#include <map>

namespace tv {

namespace {

/// Short reads only: it is asked of a dataset that may have failed to parse (see getShortString).
std::string kindOf(DcmItem& ds) {
  const std::string sopClass = dicom::getShortString(ds, DCM_SOPClassUID);
  const std::string modality = dicom::getShortString(ds, DCM_Modality, 16);
  if (sopClass == kSegmentationStorageUid || (sopClass.empty() && modality == "SEG")) return "SEG";
  if (sopClass == kRtStructureSetStorageUid || (sopClass.empty() && modality == "RTSTRUCT")) return "RTSTRUCT";
  return "";
}

void addUnique(std::vector<std::string>& list, const std::string& value) {
  if (!value.empty() && std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
}

/// SEG headers through dcmdata rather than DcmSegmentation: a listing must not fail on what only
/// the pixel reader needs (e.g. a missing NumberOfFrames), and it reads no frames.
void inspectSeg(DcmDataset& ds, SegmentationObject& object) {
  object.segmentationType = dicom::getString(ds, DCM_SegmentationType);
  object.maxFractionalValue = int(dicom::getInt(ds, DCM_MaximumFractionalValue).value_or(0));
  object.rows = int(dicom::getInt(ds, DCM_Rows).value_or(0));
  object.columns = int(dicom::getInt(ds, DCM_Columns).value_or(0));
  for (unsigned long i = 0;; ++i) {
    DcmItem* series = dicom::itemAt(ds, DCM_ReferencedSeriesSequence, i);
    if (!series) break;
    const std::string uid = dicom::getString(*series, DCM_SeriesInstanceUID);
    if (!uid.empty()) object.referencedSeriesUids.push_back(uid);
    for (unsigned long k = 0;; ++k) {
      DcmItem* instance = dicom::itemAt(*series, DCM_ReferencedInstanceSequence, k);
      if (!instance) break;
      addUnique(object.referencedInstanceUids, dicom::getString(*instance, DCM_ReferencedSOPInstanceUID));
    }
  }
  for (unsigned long i = 0;; ++i) {
    DcmItem* segment = dicom::itemAt(ds, DCM_SegmentSequence, i);
    if (!segment) break;
    SegmentDescription d;
    d.number = int(dicom::getInt(*segment, DCM_SegmentNumber).value_or(0));
    d.label = dicom::getString(*segment, DCM_SegmentLabel);
    d.algorithmType = dicom::getString(*segment, DCM_SegmentAlgorithmType);
    object.segments.push_back(d);
  }
  if (object.segments.empty()) throw InputError(object.path, "DICOM SEG without SegmentSequence (corrupt)");
  if (object.segmentationType != "BINARY" && object.segmentationType != "FRACTIONAL")
    throw InputError(object.path, "SegmentationType '" + object.segmentationType +
                                      "' is not supported (BINARY or FRACTIONAL)");

  // Frames per segment: the per-frame Segment Identification, or the shared one.
  std::map<int, std::size_t> framesPerSegment;
  DcmItem* shared = dicom::firstItem(ds, DCM_SharedFunctionalGroupsSequence);
  DcmItem* sharedId = shared ? dicom::firstItem(*shared, DCM_SegmentIdentificationSequence) : nullptr;
  std::size_t perFrameItems = 0;
  for (unsigned long f = 0;; ++f, ++perFrameItems) {
    DcmItem* perFrame = dicom::itemAt(ds, DCM_PerFrameFunctionalGroupsSequence, f);
    if (!perFrame) break;
    if (DcmItem* derivation = dicom::firstItem(*perFrame, DCM_DerivationImageSequence))
      for (unsigned long k = 0;; ++k) {
        DcmItem* source = dicom::itemAt(*derivation, DCM_SourceImageSequence, k);
        if (!source) break;
        addUnique(object.referencedInstanceUids, dicom::getString(*source, DCM_ReferencedSOPInstanceUID));
      }
    DcmItem* id = dicom::firstItem(*perFrame, DCM_SegmentIdentificationSequence);
    if (!id) id = sharedId;
    if (id) framesPerSegment[int(dicom::getInt(*id, DCM_ReferencedSegmentNumber).value_or(0))]++;
  }
  for (auto& s : object.segments) s.frameCount = framesPerSegment[s.number];

  const auto numberOfFrames = dicom::getInt(ds, DCM_NumberOfFrames);
  object.frameCount = numberOfFrames ? std::size_t(std::max(0L, *numberOfFrames)) : perFrameItems;
  // Truncation: DCMTK reads a file cut inside the pixel data without complaint, so compare the
  // bytes present with what the header promises (native transfer syntaxes only).
  DcmElement* pixels = nullptr;
  if (ds.findAndGetElement(DCM_PixelData, pixels).bad() || !pixels)
    throw InputError(object.path, "DICOM SEG without PixelData (corrupt or truncated)");
  if (numberOfFrames && !DcmXfer(ds.getOriginalXfer()).isEncapsulated()) {
    const std::size_t pixelsTotal = std::size_t(object.rows) * std::size_t(object.columns) * object.frameCount;
    const std::size_t expected = object.segmentationType == "BINARY" ? (pixelsTotal + 7) / 8 : pixelsTotal;
    // The value is read lazily: loading it is what finds a file cut inside the pixel data.
    if (pixels->loadAllDataIntoMemory().bad())
      throw InputError(object.path, "pixel data truncated (the file ends inside it)");
    if (pixels->getLength() < expected)
      throw InputError(object.path, "pixel data truncated: " + std::to_string(pixels->getLength()) + " bytes, " +
                                        std::to_string(expected) + " expected for " + std::to_string(object.frameCount) +
                                        " frames of " + std::to_string(object.rows) + " x " +
                                        std::to_string(object.columns));
  }
}

std::string lowercase(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

} // namespace

std::optional<SegmentationObject> inspectSegmentation(const std::string& path) {
  registerDicomCodecs(); // also quiets DCMTK's logging
  DcmFileFormat file;
  // Header first: most files met in a folder scan are images and need no more.
  OFCondition status = file.loadFileUntilTag(path.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength,
                                             ERM_autoDetect, DCM_PixelData);
  // What was parsed before an error stays in the dataset: a file that says it is a SEG or an
  // RTSTRUCT and then breaks off is a corrupt segmentation, not "some other file".
  const std::string kind = kindOf(*file.getDataset());
  if (kind.empty()) return std::nullopt;
  if (status.bad()) throw InputError(path, kind + " object is corrupt or truncated (" + std::string(status.text()) + ")");
  DcmFileFormat full;
  status = full.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength, ERM_autoDetect);
  if (status.bad()) throw InputError(path, kind + " object is corrupt or truncated (" + std::string(status.text()) + ")");
  DcmDataset& ds = *full.getDataset();

  SegmentationObject object;
  object.path = path;
  object.kind = kind;
  object.sopInstanceUid = dicom::getString(ds, DCM_SOPInstanceUID);
  object.seriesInstanceUid = dicom::getString(ds, DCM_SeriesInstanceUID);
  object.studyInstanceUid = dicom::getString(ds, DCM_StudyInstanceUID);
  object.patientId = dicom::getString(ds, DCM_PatientID);
  object.frameOfReferenceUid = dicom::getString(ds, DCM_FrameOfReferenceUID);
  object.seriesDescription = dicom::getString(ds, DCM_SeriesDescription);
  if (kind == "SEG") inspectSeg(ds, object);
  else inspectRtStruct(ds, object);
  if (!object.referencedSeriesUids.empty()) object.referencedSeriesUid = object.referencedSeriesUids.front();
  return object;
}

std::string listSegments(const SegmentationObject& object) {
  std::string list;
  for (const auto& s : object.segments) list += (list.empty() ? "" : ", ") + std::to_string(s.number) + " " + s.label;
  return list.empty() ? "none" : list;
}

int selectSegment(const SegmentationObject& object, const std::string& numberOrLabel) {
  if (numberOrLabel.empty()) {
    if (object.segments.size() == 1) return object.segments.front().number;
    throw InputError(object.path, std::to_string(object.segments.size()) +
                                      " segments; choose one with --segment NUMBER or LABEL (" + listSegments(object) + ")");
  }
  const bool numeric = std::all_of(numberOrLabel.begin(), numberOrLabel.end(),
                                   [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  if (numeric && numberOrLabel.size() < 10) {
    const long number = std::stol(numberOrLabel);
    for (const auto& s : object.segments)
      if (s.number == number) return s.number;
  }
  // Labels: exact first, then ignoring case; two matches are ambiguous, never a guess.
  for (const bool ignoreCase : {false, true}) {
    std::vector<int> matches;
    for (const auto& s : object.segments)
      if (ignoreCase ? lowercase(s.label) == lowercase(numberOrLabel) : s.label == numberOrLabel) matches.push_back(s.number);
    if (matches.size() == 1) return matches.front();
    if (matches.size() > 1)
      throw InputError(object.path, "segment label '" + numberOrLabel + "' is ambiguous (" + listSegments(object) +
                                        "); choose by number");
  }
  throw InputError(object.path, "no segment '" + numberOrLabel + "' (segments: " + listSegments(object) + ")");
}

ImageU8 readSegmentationMask(const SegmentationObject& object, int segmentNumber, const DicomSeries& reference,
                             std::vector<std::string>* warnings) {
  std::vector<std::string> ignored;
  std::vector<std::string>& sink = warnings ? *warnings : ignored;
  if (object.kind == "SEG") return readDicomSegMask(object, segmentNumber, reference, sink);
  if (object.kind == "RTSTRUCT") return readRtStructMask(object, segmentNumber, reference, sink);
  throw InputError(object.path, "not a SEG or RTSTRUCT object");
}

} // namespace tv
