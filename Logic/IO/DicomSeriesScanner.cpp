#include "IO/DicomSeriesScanner.h"

#include "Core/Error.h"
#include "Core/GeometryValidation.h"
#include "Core/MemoryLimits.h"
#include "IO/DicomAttributes.h"
#include "IO/DicomCodecs.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcxfer.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>
#include <sstream>

namespace fs = std::filesystem;

namespace tv {

std::string DicomSeries::pixelType() const {
  std::string base = pixelRepresentation == 1 ? "int" : "uint";
  return base + std::to_string(bitsAllocated);
}

namespace {

struct FrameHeader {
  glm::dvec3 position{0.0};
  bool hasPosition = false;
  double slope = 1.0, intercept = 0.0;
};

struct FileHeader {
  std::string path;
  DicomSeries common; // header fields shared by the series (slices left empty)
  glm::dvec3 rowDirection{1, 0, 0}, columnDirection{0, 1, 0};
  glm::dvec2 pixelSpacing{1.0, 1.0}; // (between columns = along a row, between rows)
  bool hasOrientation = false, hasPixelSpacing = false;
  double sliceSpacing = 0.0; // SpacingBetweenSlices or SliceThickness, 0 if absent
  std::string echo;
  std::vector<FrameHeader> frames;
  std::vector<std::string> notes;
};

std::string conditionText(const OFCondition& c) { return c.text(); }

/// Reads ImageOrientationPatient; false when absent, InputError naming `path` when present
/// but not two finite orthonormal vectors (NaN, inf, zero, row = column, not unit).
bool readOrientation(DcmItem& item, const std::string& path, glm::dvec3& row, glm::dvec3& column) {
  const auto v = dicom::getDoubles(item, DCM_ImageOrientationPatient);
  if (v.empty()) return false;
  if (v.size() != 6) throw InputError(path, "ImageOrientationPatient has " + std::to_string(v.size()) + " values, 6 expected");
  std::tie(row, column) = checkedDirections(path, "ImageOrientationPatient", glm::dvec3(v[0], v[1], v[2]), glm::dvec3(v[3], v[4], v[5]));
  return true;
}

bool readPosition(DcmItem& item, const std::string& path, glm::dvec3& position) {
  const auto v = dicom::getDoubles(item, DCM_ImagePositionPatient);
  if (v.empty()) return false;
  if (v.size() != 3) throw InputError(path, "ImagePositionPatient has " + std::to_string(v.size()) + " values, 3 expected");
  position = glm::dvec3(v[0], v[1], v[2]);
  checkPosition(path, "ImagePositionPatient", position);
  return true;
}

bool readPixelSpacing(DcmItem& item, const std::string& path, glm::dvec2& spacing) {
  const auto v = dicom::getDoubles(item, DCM_PixelSpacing);
  if (v.empty()) return false;
  if (v.size() != 2) throw InputError(path, "PixelSpacing has " + std::to_string(v.size()) + " values, 2 expected");
  checkSpacing(path, "PixelSpacing", v[0]);
  checkSpacing(path, "PixelSpacing", v[1]);
  // PixelSpacing is (row spacing, column spacing): the first value is the distance
  // between rows, i.e. along the column direction.
  spacing = glm::dvec2(v[1], v[0]);
  return true;
}

/// SpacingBetweenSlices or SliceThickness: absent, zero or negative (as some writers put
/// in localizers) mean "not given"; any other value must be a sane spacing.
std::optional<double> readSliceSpacing(DcmItem& item, const std::string& path, const DcmTagKey& tag, const char* field) {
  const auto v = dicom::getDoubles(item, tag);
  if (v.empty() || v[0] <= 0) return std::nullopt;
  checkSpacing(path, field, v[0]);
  return v[0];
}

void readRescale(DcmItem& item, FrameHeader& frame) {
  if (auto s = dicom::getDouble(item, DCM_RescaleSlope)) frame.slope = *s == 0.0 ? 1.0 : *s;
  if (auto i = dicom::getDouble(item, DCM_RescaleIntercept)) frame.intercept = *i;
}

/// Before anything is sized by them: Rows × Columns × NumberOfFrames × BitsAllocated / 8
/// must fit the file (uncompressed) or at least leave a byte per frame (compressed), and the
/// file's own volume must fit the caps and the memory available. A 20 KB file claiming
/// 65536 frames is refused here, not after allocating gigabytes.
void checkDeclaredPixelBytes(const std::string& path, long rows, long columns, long frames, long bitsAllocated, bool encapsulated) {
  const std::string dims = std::to_string(columns) + "x" + std::to_string(rows) + "x" + std::to_string(frames);
  if (std::size_t(frames) > kMaxDimension)
    throw InputError(path, "NumberOfFrames " + std::to_string(frames) + " is beyond " + std::to_string(kMaxDimension));
  std::error_code ec;
  const std::uintmax_t fileBytes = fs::file_size(path, ec);
  // Each factor is at most 2^16 (Rows, Columns are 16-bit; frames checked above), bits at most 32.
  const std::uintmax_t declared = std::uintmax_t(rows) * std::uintmax_t(columns) * std::uintmax_t(frames) * std::uintmax_t(bitsAllocated / 8);
  if (!ec && !encapsulated && declared > fileBytes)
    throw InputError(path, "pixel data truncated: Rows x Columns x NumberOfFrames (" + dims + ") x " + std::to_string(bitsAllocated / 8) +
                               " bytes = " + std::to_string(declared) + " bytes declared, the file has " + std::to_string(fileBytes));
  if (!ec && encapsulated && std::uintmax_t(frames) > fileBytes)
    throw InputError(path, "pixel data truncated: " + std::to_string(frames) + " compressed frames declared in a file of " +
                               std::to_string(fileBytes) + " bytes");
  checkAllocation(path, {std::size_t(columns), std::size_t(rows), std::size_t(frames)}, sizeof(float));
}

/// SEG and RTSTRUCT objects, by SOP class (or Modality where the class is missing).
/// Short reads only: it is asked of files that failed to parse, too.
bool isSegmentationObject(DcmItem& ds) {
  const std::string sopClass = dicom::getShortString(ds, DCM_SOPClassUID);
  const std::string modality = dicom::getShortString(ds, DCM_Modality, 16);
  return sopClass == kSegmentationStorageUid || sopClass == kRtStructureSetStorageUid ||
         (sopClass.empty() && (modality == "SEG" || modality == "RTSTRUCT"));
}

/// Reads one file's header; returns false with `reason` for files that are not DICOM images
/// (with `segmentation` set for SEG and RTSTRUCT objects, which go to the scan's segmentations).
bool readHeader(const std::string& path, FileHeader& out, std::string& reason, bool& segmentation) {
  DcmFileFormat file;
  const OFCondition status =
      file.loadFileUntilTag(path.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength,
                            ERM_autoDetect, DCM_PixelData);
  if (status.bad()) {
    // A segmentation cut short is reported by inspectSegmentation, not skipped as unreadable.
    segmentation = isSegmentationObject(*file.getDataset());
    reason = "not a readable DICOM file (" + conditionText(status) + ")";
    return false;
  }
  DcmDataset& ds = *file.getDataset();
  DcmMetaInfo& meta = *file.getMetaInfo();
  // Every string in UTF-8 by the file's SpecificCharacterSet (ISO_IR 100 "été" and the like;
  // DCMTK converts through glibc's iconv). What cannot be converted (an illegal byte, an
  // unknown character set) stays as it was and getString escapes it.
  ds.convertToUTF8();
  const std::string mediaClass = dicom::getString(meta, DCM_MediaStorageSOPClassUID);
  if (mediaClass == UID_MediaStorageDirectoryStorage) {
    reason = "DICOMDIR (a directory, not an image)";
    return false;
  }
  if (isSegmentationObject(ds)) {
    segmentation = true;
    reason = "segmentation object";
    return false;
  }
  const auto rows = dicom::getInt(ds, DCM_Rows);
  const auto columns = dicom::getInt(ds, DCM_Columns);
  const auto bitsAllocated = dicom::getInt(ds, DCM_BitsAllocated);
  if (!rows || !columns || !bitsAllocated) {
    reason = dicom::getString(ds, DCM_SOPClassUID).empty() ? "not a DICOM file (no SOP class, no image attributes)"
                                                           : "DICOM object without image (no Rows/Columns/BitsAllocated)";
    return false;
  }
  const long samples = dicom::getInt(ds, DCM_SamplesPerPixel).value_or(1);
  if (samples != 1) {
    reason = "colour image (SamplesPerPixel " + std::to_string(samples) + ") is not supported";
    return false;
  }
  if (*bitsAllocated != 8 && *bitsAllocated != 16 && *bitsAllocated != 32) {
    reason = "BitsAllocated " + std::to_string(*bitsAllocated) + " is not supported (8, 16 or 32)";
    return false;
  }
  if (*rows <= 0 || *columns <= 0) {
    reason = "image has zero rows or columns";
    return false;
  }

  out.path = path;
  DicomSeries& c = out.common;
  c.seriesInstanceUid = dicom::getString(ds, DCM_SeriesInstanceUID, "(no SeriesInstanceUID)");
  c.uid = c.seriesInstanceUid;
  c.studyInstanceUid = dicom::getString(ds, DCM_StudyInstanceUID);
  c.frameOfReferenceUid = dicom::getString(ds, DCM_FrameOfReferenceUID);
  c.sopClassUid = dicom::getString(ds, DCM_SOPClassUID);
  c.modality = dicom::getString(ds, DCM_Modality);
  c.description = dicom::getString(ds, DCM_SeriesDescription);
  c.studyDescription = dicom::getString(ds, DCM_StudyDescription);
  c.patientId = dicom::getString(ds, DCM_PatientID);
  c.patientName = dicom::getString(ds, DCM_PatientName);
  c.studyDate = dicom::getString(ds, DCM_StudyDate);
  c.seriesDate = dicom::getString(ds, DCM_SeriesDate);
  c.seriesTime = dicom::getString(ds, DCM_SeriesTime);
  c.imageType = dicom::getString(ds, DCM_ImageType);
  c.seriesNumber = int(dicom::getInt(ds, DCM_SeriesNumber).value_or(0));
  c.rows = int(*rows);
  c.columns = int(*columns);
  c.bitsAllocated = int(*bitsAllocated);
  c.bitsStored = int(dicom::getInt(ds, DCM_BitsStored).value_or(*bitsAllocated));
  c.pixelRepresentation = int(dicom::getInt(ds, DCM_PixelRepresentation).value_or(0));
  c.transferSyntax = DcmXfer(ds.getOriginalXfer()).getXferName();
  {
    const auto centre = dicom::getDouble(ds, DCM_WindowCenter), width = dicom::getDouble(ds, DCM_WindowWidth);
    if (centre && width && *width > 0) c.windowCenter = centre, c.windowWidth = width;
  }
  out.echo = dicom::getString(ds, DCM_EchoNumbers);
  if (dicom::getString(ds, DCM_PhotometricInterpretation) == "MONOCHROME1")
    out.notes.push_back("MONOCHROME1: low values display bright; values are kept as stored");

  out.hasOrientation = readOrientation(ds, path, out.rowDirection, out.columnDirection);
  out.hasPixelSpacing = readPixelSpacing(ds, path, out.pixelSpacing);
  if (auto s = readSliceSpacing(ds, path, DCM_SpacingBetweenSlices, "SpacingBetweenSlices")) out.sliceSpacing = *s;
  else if (auto t = readSliceSpacing(ds, path, DCM_SliceThickness, "SliceThickness")) out.sliceSpacing = *t;

  FrameHeader base;
  base.hasPosition = readPosition(ds, path, base.position);
  readRescale(ds, base);

  const long frames = std::max(1L, dicom::getInt(ds, DCM_NumberOfFrames).value_or(1));
  checkDeclaredPixelBytes(path, *rows, *columns, frames, *bitsAllocated, DcmXfer(ds.getOriginalXfer()).isEncapsulated());
  // Enhanced multi-frame objects keep geometry in functional groups: shared first,
  // then per frame (which overrides shared).
  if (DcmItem* shared = dicom::firstItem(ds, DCM_SharedFunctionalGroupsSequence)) {
    if (DcmItem* o = dicom::firstItem(*shared, DCM_PlaneOrientationSequence))
      out.hasOrientation = readOrientation(*o, path, out.rowDirection, out.columnDirection) || out.hasOrientation;
    if (DcmItem* m = dicom::firstItem(*shared, DCM_PixelMeasuresSequence)) {
      out.hasPixelSpacing = readPixelSpacing(*m, path, out.pixelSpacing) || out.hasPixelSpacing;
      if (auto s = readSliceSpacing(*m, path, DCM_SpacingBetweenSlices, "SpacingBetweenSlices")) out.sliceSpacing = *s;
      else if (auto t = readSliceSpacing(*m, path, DCM_SliceThickness, "SliceThickness"); t && out.sliceSpacing == 0) out.sliceSpacing = *t;
    }
    if (DcmItem* p = dicom::firstItem(*shared, DCM_PixelValueTransformationSequence)) readRescale(*p, base);
  }
  out.frames.assign(std::size_t(frames), base);
  bool perFramePositions = false;
  for (long f = 0; f < frames; ++f) {
    DcmItem* perFrame = dicom::itemAt(ds, DCM_PerFrameFunctionalGroupsSequence, std::size_t(f));
    if (!perFrame) break;
    FrameHeader& fh = out.frames[std::size_t(f)];
    if (DcmItem* p = dicom::firstItem(*perFrame, DCM_PlanePositionSequence)) {
      fh.hasPosition = readPosition(*p, path, fh.position);
      perFramePositions = perFramePositions || fh.hasPosition;
    }
    if (DcmItem* o = dicom::firstItem(*perFrame, DCM_PlaneOrientationSequence))
      out.hasOrientation = readOrientation(*o, path, out.rowDirection, out.columnDirection) || out.hasOrientation;
    if (DcmItem* v = dicom::firstItem(*perFrame, DCM_PixelValueTransformationSequence)) readRescale(*v, fh);
  }
  if (frames > 1 && !perFramePositions) {
    // Legacy multi-frame: one position, frames stacked along the normal.
    const glm::dvec3 normal = glm::cross(out.rowDirection, out.columnDirection);
    const double step = out.sliceSpacing > 0 ? out.sliceSpacing : 1.0;
    for (long f = 0; f < frames; ++f) out.frames[std::size_t(f)].position = base.position + normal * (step * double(f));
    out.notes.push_back("multi-frame file without per-frame positions: frames stacked along the slice normal every " +
                        std::to_string(step) + " mm");
  }
  if (!out.hasOrientation) out.notes.push_back("no ImageOrientationPatient: axial orientation assumed");
  if (!out.hasPixelSpacing) out.notes.push_back("no PixelSpacing: 1 mm assumed");
  if (!base.hasPosition && !perFramePositions) out.notes.push_back("no ImagePositionPatient: slices ordered by InstanceNumber");

  if (c.modality == "PT") {
    PetAttributes pet;
    pet.units = dicom::getString(ds, DCM_Units);
    pet.decayCorrection = dicom::getString(ds, DCM_DecayCorrection);
    pet.correctedImage = dicom::getString(ds, DCM_CorrectedImage);
    pet.patientWeightKg = dicom::getDouble(ds, DCM_PatientWeight).value_or(0.0);
    pet.seriesDate = c.seriesDate;
    pet.seriesTime = c.seriesTime;
    if (DcmItem* r = dicom::firstItem(ds, DCM_RadiopharmaceuticalInformationSequence)) {
      pet.injectedDoseBq = dicom::getDouble(*r, DCM_RadionuclideTotalDose).value_or(0.0);
      pet.halfLifeSeconds = dicom::getDouble(*r, DCM_RadionuclideHalfLife).value_or(0.0);
      pet.injectionDateTime = dicom::getString(*r, DCM_RadiopharmaceuticalStartDateTime);
      pet.injectionTime = dicom::getString(*r, DCM_RadiopharmaceuticalStartTime);
    }
    c.pet = pet;
  }
  // Acquisition time per file, for PET's earliest acquisition (QIBA).
  out.common.slices.push_back({});
  out.common.slices.back().acquisitionDate = dicom::getString(ds, DCM_AcquisitionDate);
  out.common.slices.back().acquisitionTime = dicom::getString(ds, DCM_AcquisitionTime);
  out.common.slices.back().sopInstanceUid = dicom::getString(ds, DCM_SOPInstanceUID);
  if (!base.hasPosition && !perFramePositions) {
    const double instance = double(dicom::getInt(ds, DCM_InstanceNumber).value_or(0));
    const glm::dvec3 normal = glm::cross(out.rowDirection, out.columnDirection);
    for (auto& f : out.frames) f.position = normal * instance;
  }
  return true;
}

std::string roundedVector(const glm::dvec3& v) {
  std::ostringstream s;
  for (int a = 0; a < 3; ++a) s << std::lround(v[a] * 1e4) << ",";
  return s.str();
}

std::string groupKey(const FileHeader& h) {
  return h.common.seriesInstanceUid + "|" + roundedVector(h.rowDirection) + roundedVector(h.columnDirection) + "|" +
         std::to_string(h.common.rows) + "x" + std::to_string(h.common.columns) + "|" + h.echo + "|" +
         h.common.imageType + "|" + std::to_string(h.common.bitsAllocated);
}

std::string formatMm(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

} // namespace

void finalizeSeriesGeometry(DicomSeries& series, const glm::dvec3& row, const glm::dvec3& column,
                            const glm::dvec2& pixelSpacing, double fallbackSliceSpacing) {
  const glm::dvec3 normal = glm::normalize(glm::cross(row, column));
  auto along = [&](const DicomSlice& s) { return glm::dot(s.position, normal); };
  std::stable_sort(series.slices.begin(), series.slices.end(),
                   [&](const DicomSlice& a, const DicomSlice& b) { return along(a) < along(b); });

  // Duplicate positions: keep the first, warn about the rest.
  std::vector<DicomSlice> unique;
  for (const auto& s : series.slices) {
    if (!unique.empty() && std::abs(along(s) - along(unique.back())) < 1e-3) {
      series.warnings.push_back("duplicate slice position " + formatMm(along(s)) + " mm along the normal: " + s.path +
                                " ignored, " + unique.back().path + " kept");
      continue;
    }
    unique.push_back(s);
  }
  series.slices = std::move(unique);

  double sliceSpacing = fallbackSliceSpacing > 0 ? fallbackSliceSpacing : 1.0;
  if (series.slices.size() > 1) {
    std::vector<double> steps;
    for (std::size_t i = 1; i < series.slices.size(); ++i)
      steps.push_back(along(series.slices[i]) - along(series.slices[i - 1]));
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    sliceSpacing = sorted[sorted.size() / 2];
    double minStep = 1e300, maxStep = 0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (steps[i] > 1.5 * sliceSpacing) {
        const long missing = std::lround(steps[i] / sliceSpacing) - 1;
        series.warnings.push_back("gap of " + formatMm(steps[i]) + " mm between slices at " +
                                  formatMm(along(series.slices[i])) + " and " + formatMm(along(series.slices[i + 1])) +
                                  " mm (about " + std::to_string(missing) + " missing; not interpolated)");
        continue;
      }
      minStep = std::min(minStep, steps[i]);
      maxStep = std::max(maxStep, steps[i]);
    }
    if (maxStep - minStep > 0.01 * sliceSpacing)
      series.warnings.push_back("uneven slice spacing: steps from " + formatMm(minStep) + " to " + formatMm(maxStep) +
                                " mm; the median " + formatMm(sliceSpacing) + " mm is used");
    // Positions off the normal line (e.g. gantry tilt) make a sheared grid.
    const glm::dvec3 first = series.slices.front().position;
    double worstOffset = 0;
    for (const auto& s : series.slices) {
      const glm::dvec3 d = s.position - first;
      worstOffset = std::max(worstOffset, glm::length(d - normal * glm::dot(d, normal)));
    }
    if (worstOffset > 0.01 * std::min(pixelSpacing.x, pixelSpacing.y))
      series.warnings.push_back("slice positions drift " + formatMm(worstOffset) +
                                " mm off the slice normal (gantry tilt or shear); the grid assumes no shear");
  }

  Geometry& g = series.geometry;
  g.size = {std::size_t(series.columns), std::size_t(series.rows), series.slices.size()};
  g.spacing = glm::dvec3(pixelSpacing.x, pixelSpacing.y, sliceSpacing);
  g.origin = series.slices.empty() ? glm::dvec3(0.0) : series.slices.front().position;
  g.direction = glm::dmat3(row, column, normal);
  // Each field was checked where it was read; what the slices' positions imply is checked here.
  const std::string subject = series.slices.empty() ? series.uid : series.slices.front().path;
  if (series.slices.size() > 1) checkSpacing(subject, "slice spacing from ImagePositionPatient", sliceSpacing);
  checkGeometry(subject, g);
}

DicomScanResult scanDicom(const std::string& path, ProgressReporter& progress) {
  registerDicomCodecs(); // also quiets DCMTK's own logging: we report problems ourselves
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, "no such file or folder");

  std::vector<std::string> files;
  if (fs::is_directory(status)) {
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw InputError(path, "cannot read folder (" + ec.message() + ")");
    for (const auto& entry : it)
      if (entry.is_regular_file(ec)) files.push_back(entry.path().string());
    if (files.empty()) throw InputError(path, "folder is empty (no files)");
    std::sort(files.begin(), files.end()); // deterministic order; slices are re-sorted by position
  } else {
    files.push_back(path);
  }

  DicomScanResult result;
  std::map<std::string, std::vector<FileHeader>> groups;
  std::vector<std::string> encounterOrder; // parts are numbered in the order files were met
  // Headers in parallel (TBB), a chunk at a time so the progress line moves; the results are
  // taken in file order, so the first bad file in that order is the one reported, as before.
  struct Scanned {
    FileHeader header;
    std::string reason;
    bool read = false, segmentation = false;
    std::exception_ptr error;
  };
  std::vector<Scanned> scanned(files.size());
  constexpr std::size_t kChunk = 32;
  for (std::size_t start = 0; start < files.size(); start += kChunk) {
    progress.step(double(start) / double(files.size()), "scanning DICOM headers");
    tbb::parallel_for(start, std::min(files.size(), start + kChunk), [&](std::size_t i) {
      Scanned& s = scanned[i];
      try {
        s.read = readHeader(files[i], s.header, s.reason, s.segmentation);
      } catch (...) {
        s.error = std::current_exception();
      }
    });
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    auto& [header, reason, read, segmentation, error] = scanned[i];
    if (error) std::rethrow_exception(error);
    if (!read) {
      if (segmentation) {
        if (auto object = inspectSegmentation(files[i])) {
          result.segmentations.push_back(std::move(*object));
          continue;
        }
      }
      if (files.size() == 1) throw InputError(files[i], reason);
      result.skipped.push_back(files[i] + ": " + reason);
      continue;
    }
    const std::string key = groupKey(header);
    if (!groups.count(key)) encounterOrder.push_back(key);
    groups[key].push_back(std::move(header));
  }
  if (groups.empty() && result.segmentations.empty())
    throw InputError(path, "no DICOM image among " + std::to_string(files.size()) + " files (first: " +
                               result.skipped.front() + ")");

  std::map<std::string, int> partsPerUid;
  for (const auto& [key, headers] : groups) partsPerUid[headers.front().common.seriesInstanceUid]++;
  std::map<std::string, int> partIndex;

  for (const std::string& key : encounterOrder) {
    std::vector<FileHeader>& headers = groups[key];
    DicomSeries series = headers.front().common;
    series.slices.clear();
    const FileHeader& first = headers.front();
    const int parts = partsPerUid[series.seriesInstanceUid];
    if (parts > 1) {
      const int part = ++partIndex[series.seriesInstanceUid];
      series.uid = series.seriesInstanceUid + "#" + std::to_string(part);
      series.warnings.push_back("series " + series.seriesInstanceUid + " split into " + std::to_string(parts) +
                                " parts (orientation, size, echo or image type differ); this is part " +
                                std::to_string(part));
    }
    std::vector<std::string> notes;
    std::string earliestDate, earliestTime;
    std::optional<double> earliest;
    for (FileHeader& h : headers) {
      for (auto& n : h.notes)
        if (std::find(notes.begin(), notes.end(), n) == notes.end()) notes.push_back(n);
      const DicomSlice timing = h.common.slices.front();
      if (auto t = dicom::secondsOf(timing.acquisitionDate, timing.acquisitionTime); t && (!earliest || *t < *earliest)) {
        earliest = t;
        earliestDate = timing.acquisitionDate;
        earliestTime = timing.acquisitionTime;
      }
      for (std::size_t f = 0; f < h.frames.size(); ++f) {
        DicomSlice s = timing;
        s.path = h.path;
        s.frame = int(f);
        s.position = h.frames[f].position;
        s.rescaleSlope = h.frames[f].slope;
        s.rescaleIntercept = h.frames[f].intercept;
        series.slices.push_back(std::move(s));
      }
      if (std::abs(h.pixelSpacing.x - first.pixelSpacing.x) > 1e-4 || std::abs(h.pixelSpacing.y - first.pixelSpacing.y) > 1e-4) {
        const std::string w = "PixelSpacing differs between slices; the first slice's is used";
        if (std::find(series.warnings.begin(), series.warnings.end(), w) == series.warnings.end()) series.warnings.push_back(w);
      }
    }
    for (auto& n : notes) series.warnings.push_back(n);
    if (series.pet) {
      series.pet->earliestAcquisitionDate = earliestDate;
      series.pet->earliestAcquisitionTime = earliestTime;
    }
    finalizeSeriesGeometry(series, first.rowDirection, first.columnDirection, first.pixelSpacing, first.sliceSpacing);
    result.series.push_back(std::move(series));
  }
  std::sort(result.series.begin(), result.series.end(), [](const DicomSeries& a, const DicomSeries& b) {
    return std::tie(a.studyInstanceUid, a.seriesNumber, a.uid) < std::tie(b.studyInstanceUid, b.seriesNumber, b.uid);
  });
  progress.step(1.0, "scanning DICOM headers");
  return result;
}

} // namespace tv
