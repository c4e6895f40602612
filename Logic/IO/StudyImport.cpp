#include "IO/StudyImport.h"

#include "Core/Error.h"
#include "Core/PendingFolder.h"
#include "IO/DicomAttributes.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

namespace fs = std::filesystem;

namespace tv {

namespace {

const char* kRoles[3] = {"T1", "T2", "PET"};

int roleIndex(const std::string& role) {
  for (int k = 0; k < 3; ++k)
    if (role == kRoles[k]) return k;
  return -1;
}

/// The attributes the scanner does not keep: the sequence parameters.
void readRoleAttributes(ImportSeries& s) {
  DcmFileFormat file;
  if (s.series.slices.empty() ||
      file.loadFileUntilTag(s.series.slices.front().path.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength,
                            ERM_autoDetect, DCM_PixelData).bad())
    return;
  DcmDataset& ds = *file.getDataset();
  MrSequenceParameters& p = s.parameters;
  p.repetitionTimeMs = dicom::getDouble(ds, DCM_RepetitionTime);
  p.echoTimeMs = dicom::getDouble(ds, DCM_EchoTime);
  p.inversionTimeMs = dicom::getDouble(ds, DCM_InversionTime);
  p.scanningSequence = dicom::getString(ds, DCM_ScanningSequence);
  p.sequenceVariant = dicom::getString(ds, DCM_SequenceVariant);
  p.contrastAgent = dicom::getString(ds, DCM_ContrastBolusAgent);
  p.protocolName = dicom::getString(ds, DCM_ProtocolName);
}

std::string dateOf(const DicomSeries& s) { return !s.studyDate.empty() ? s.studyDate : s.seriesDate; }

std::string sizeText(const Geometry& g) {
  return std::to_string(g.size[0]) + "x" + std::to_string(g.size[1]) + "x" + std::to_string(g.size[2]);
}

/// One listing line: UID, modality, description, date, size, parameters, detected role.
std::string listingLine(const ImportSeries& s) {
  std::string line = "  " + s.series.uid + "  " + s.series.modality + "  \"" + s.series.description + "\"  " +
                     dateOf(s.series) + "  " + sizeText(s.series.geometry);
  if (s.series.modality == "MR") line += "  " + describeParameters(s.parameters);
  line += "  -> " + (s.role.empty() ? std::string("no role") : s.role) + " (" + s.roleReason + ")";
  return line;
}

bool matchesUid(const ImportSeries& s, const std::string& uid) {
  return s.series.uid == uid || s.series.seriesInstanceUid == uid;
}

/// Throws when an option names a series that is not there (a typo must not be ignored).
void checkOptionUids(const std::string& folder, const std::vector<ImportSeries>& all,
                     const std::map<std::string, std::string>& byUid, const std::string& option) {
  for (const auto& [uid, value] : byUid)
    if (std::none_of(all.begin(), all.end(), [&key = uid](const ImportSeries& s) { return matchesUid(s, key); }))
      throw InputError(folder, option + " " + uid + "=" + value + ": no such series in the folder");
}

/// Days since 1970-01-01 of a DICOM date YYYYMMDD (H. Hinnant's days_from_civil; the C++17
/// library has no calendar arithmetic); nullopt for anything else.
std::optional<long> dayNumber(const std::string& date) {
  if (date.size() != 8 || date.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  long y = std::stol(date.substr(0, 4));
  const long m = std::stol(date.substr(4, 2)), d = std::stol(date.substr(6, 2));
  if (m < 1 || m > 12 || d < 1 || d > 31) return std::nullopt;
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

/// A visit: the study dates of one time point. MR and PET of one visit are often a few days
/// apart; dates within `windowDays` of a visit's first date join it (sorted dates, greedy).
struct Visit {
  std::vector<std::string> dates; ///< sorted; the first names the visit
};
std::vector<Visit> groupVisits(const std::vector<std::string>& sortedDates, int windowDays) {
  std::vector<Visit> visits;
  for (const std::string& date : sortedDates) {
    const auto day = dayNumber(date);
    if (!visits.empty()) {
      const auto first = dayNumber(visits.back().dates.front());
      if (day && first && *day - *first <= windowDays) {
        visits.back().dates.push_back(date);
        continue;
      }
    }
    visits.push_back(Visit{{date}});
  }
  return visits;
}

std::string visitText(const Visit& v) {
  if (v.dates.front().empty()) return "(no date)";
  return v.dates.size() == 1 ? v.dates.front() : v.dates.front() + ".." + v.dates.back();
}

/// The two time points as the first dates of their visits. --reference-date and
/// --followup-date may name any date of a visit.
std::string chooseDates(const std::string& folder, const std::vector<Visit>& visits, const StudyImportOptions& o,
                        std::string& followUp) {
  std::vector<std::string> dates; // the visits' first dates, sorted
  for (const Visit& v : visits) dates.push_back(v.dates.front());
  auto listing = [&visits]() {
    std::string text;
    for (const auto& v : visits) text += (text.empty() ? "" : ", ") + visitText(v);
    return text;
  };
  auto visitOf = [&visits](const std::string& date) -> std::optional<std::string> {
    for (const Visit& v : visits)
      if (std::find(v.dates.begin(), v.dates.end(), date) != v.dates.end()) return v.dates.front();
    return std::nullopt;
  };
  std::string reference, requestedFollowUp;
  if (!o.referenceDate.empty()) {
    const auto v = visitOf(o.referenceDate);
    if (!v) throw InputError(folder, "--reference-date " + o.referenceDate + ": no study on that date (visits: " + listing() + ")");
    reference = *v;
  }
  if (!o.followUpDate.empty()) {
    const auto v = visitOf(o.followUpDate);
    if (!v) throw InputError(folder, "--followup-date " + o.followUpDate + ": no study on that date (visits: " + listing() + ")");
    requestedFollowUp = *v;
  }
  if (dates.size() < 2)
    throw InputError(folder, "one visit only (" + listing() + "); a Tumorvis study compares two time points");
  if (reference.empty()) {
    if (dates.size() > 2)
      throw InputError(folder, std::to_string(dates.size()) + " visits (" + listing() +
                                   "); choose the time points with --reference-date YYYYMMDD [--followup-date YYYYMMDD]");
    reference = dates[0];
  }
  followUp = requestedFollowUp;
  if (followUp.empty()) {
    const auto after = std::upper_bound(dates.begin(), dates.end(), reference);
    if (dates.size() == 2) followUp = dates[0] == reference ? dates[1] : dates[0];
    else if (after != dates.end()) followUp = *after;
    else throw InputError(folder, "no visit after --reference-date " + reference + "; give --followup-date (visits: " + listing() + ")");
  }
  if (followUp == reference) throw InputError(folder, "--followup-date is in the reference visit " + reference);
  return reference;
}

/// The series of the plan a segmentation object belongs to: named by series UID, else by
/// the SOP instances it names; nullptr when it names no series of the patient's.
const ImportSeries* referencedSeries(const SegmentationObject& object, const std::vector<ImportSeries>& series) {
  auto names = [&object](const DicomSlice& slice) {
    return std::find(object.referencedInstanceUids.begin(), object.referencedInstanceUids.end(), slice.sopInstanceUid) !=
           object.referencedInstanceUids.end();
  };
  std::vector<const ImportSeries*> found;
  for (const ImportSeries& s : series)
    if (std::find(object.referencedSeriesUids.begin(), object.referencedSeriesUids.end(), s.series.seriesInstanceUid) !=
        object.referencedSeriesUids.end())
      found.push_back(&s);
  // A split series (UID#1, UID#2): the part holding the instances the object names.
  for (const ImportSeries* s : found)
    if (std::any_of(s->series.slices.begin(), s->series.slices.end(), names)) return s;
  if (!found.empty()) return found.front();
  for (const ImportSeries& s : series)
    if (std::any_of(s.series.slices.begin(), s.series.slices.end(), names)) return &s;
  return nullptr;
}

/// Every role series without a NIfTI mask takes the one segment of the one segmentation
/// object that references it; --segment picks among several. A segmentation of this
/// patient that references a series not in the folder is an error (the user expects it).
void assignSegmentations(const ImportCandidates& candidates, const StudyImportOptions& options, StudyImportPlan& plan) {
  const std::string& folder = candidates.sourceFolder;
  plan.segmentations = candidates.segmentations;
  std::map<const ImportSeries*, std::vector<int>> bySeries;
  for (int n = 0; n < int(plan.segmentations.size()); ++n) {
    const SegmentationObject& object = plan.segmentations[std::size_t(n)];
    if (!object.patientId.empty() && object.patientId != plan.patientId) continue; // another patient's
    const ImportSeries* s = referencedSeries(object, plan.series);
    if (!s)
      throw InputError(object.path, object.kind + " references series " +
                                        (object.referencedSeriesUid.empty() ? std::string("(none named)") : object.referencedSeriesUid) +
                                        ", which is not in " + folder);
    bySeries[s].push_back(n);
  }
  for (ImportSeries& s : plan.series) {
    if (roleIndex(s.role) < 0 || !s.maskFile.empty() || !bySeries.count(&s)) continue;
    std::string selector;
    for (const auto& [uid, value] : options.segments)
      if (matchesUid(s, uid)) selector = value;
    std::vector<std::pair<int, int>> choices; // (object, segment number)
    std::string listing;
    for (int n : bySeries[&s]) {
      const SegmentationObject& object = plan.segmentations[std::size_t(n)];
      listing += "\n  " + object.path + " (" + object.kind + "): " + listSegments(object);
      try {
        choices.push_back({n, selectSegment(object, selector)});
      } catch (const InputError&) {
        // this object has several segments, or none that fits: listed below if nothing fits
      }
    }
    if (choices.size() != 1)
      throw InputError(folder, "series " + s.series.uid + " (" + s.role + ") has " +
                                   (choices.empty() ? "no single segment" + (selector.empty() ? std::string() : " matching '" + selector + "'")
                                                    : std::to_string(choices.size()) + " segmentations") +
                                   "; pick one with --segment " + s.series.uid + "=NUMBER_OR_LABEL:" + listing);
    s.segmentation = choices.front().first;
    s.segmentNumber = choices.front().second;
  }
}


} // namespace

ImportCandidates scanImportCandidates(const std::string& folder, ProgressReporter& progress) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(folder, "not a folder (study import reads an archive folder)");
  DicomScanResult scan = scanDicom(folder, progress);
  ImportCandidates candidates;
  candidates.sourceFolder = fs::absolute(folder).lexically_normal().string();
  candidates.skipped = std::move(scan.skipped);
  candidates.segmentations = std::move(scan.segmentations);
  for (DicomSeries& s : scan.series) {
    ImportSeries entry;
    entry.series = std::move(s);
    readRoleAttributes(entry);
    const SeriesRoleGuess guess = classifySeriesRole(entry.series.modality, entry.parameters, entry.series.description);
    entry.role = guess.role;
    entry.roleReason = guess.reason;
    candidates.series.push_back(std::move(entry));
  }
  return candidates;
}

StudyImportPlan planStudyImport(const std::string& folder, const StudyImportOptions& options, ProgressReporter& progress) {
  return planStudyImport(scanImportCandidates(folder, progress), options);
}

StudyImportPlan planStudyImport(const ImportCandidates& candidates, const StudyImportOptions& options) {
  const std::string& folder = candidates.sourceFolder;
  StudyImportPlan plan;
  plan.sourceFolder = candidates.sourceFolder;
  plan.skipped = candidates.skipped;

  // Patients: one per PatientID (the name where the ID is empty).
  std::map<std::string, std::vector<const ImportSeries*>> patients;
  for (const auto& s : candidates.series)
    patients[s.series.patientId.empty() ? s.series.patientName : s.series.patientId].push_back(&s);
  std::string patient = options.patientId;
  if (patient.empty()) {
    if (patients.size() > 1) {
      std::string message = std::to_string(patients.size()) + " patients in the folder; pick one with --patient ID:";
      for (const auto& [id, list] : patients)
        message += "\n  " + id + "  \"" + list.front()->series.patientName + "\"  " + std::to_string(list.size()) + " series";
      throw InputError(folder, message);
    }
    patient = patients.begin()->first;
  }
  if (!patients.count(patient)) throw InputError(folder, "--patient " + patient + ": no such patient in the folder");
  plan.patientId = patient;
  plan.patientName = patients[patient].front()->series.patientName;
  for (const ImportSeries* s : patients[patient]) plan.series.push_back(*s);
  checkOptionUids(folder, plan.series, options.roles, "--role");
  checkOptionUids(folder, plan.series, options.masks, "--mask");
  checkOptionUids(folder, plan.series, options.segments, "--segment");
  for (const auto& [uid, role] : options.roles)
    if (roleIndex(role) < 0 && role != "none")
      throw InputError(folder, "--role " + uid + "=" + role + ": the role is T1, T2, PET or none");

  for (ImportSeries& s : plan.series) {
    std::string forced;
    for (const auto& [uid, role] : options.roles)
      if (matchesUid(s, uid)) forced = role;
    if (!forced.empty()) {
      s.role = forced == "none" ? "" : forced;
      s.roleReason = "--role";
    }
    for (const auto& [uid, mask] : options.masks)
      if (matchesUid(s, uid)) s.maskFile = mask;
  }

  std::vector<std::string> dates;
  for (const auto& s : plan.series) dates.push_back(dateOf(s.series));
  std::sort(dates.begin(), dates.end());
  dates.erase(std::unique(dates.begin(), dates.end()), dates.end());
  const std::vector<Visit> visits = groupVisits(dates, options.visitWindowDays);
  std::string followUp;
  const std::string reference = chooseDates(folder, visits, options, followUp);
  for (int t = 0; t < 2; ++t) {
    ImportTimePoint& tp = plan.timePoints[std::size_t(t)];
    tp.date = t == 0 ? reference : followUp;
    for (const Visit& v : visits)
      if (v.dates.front() == tp.date) tp.dates = v.dates;
    if (tp.dates.size() > 1)
      plan.notes.push_back("tp" + std::to_string(t + 1) + ": one visit of " + std::to_string(tp.dates.size()) + " study dates " +
                           visitText(Visit{tp.dates}) + " (within --visit-days " + std::to_string(options.visitWindowDays) + ")");
  }
  auto inTimePoint = [](const ImportTimePoint& tp, const ImportSeries& s) {
    return std::find(tp.dates.begin(), tp.dates.end(), dateOf(s.series)) != tp.dates.end();
  };

  // Roles: at most one series per role and time point, the reference T1 always, and no
  // series left without a role in those visits unless --role none says so. A role without
  // a series (a patient without PET) is absent from the study, not an error; when the roles
  // cannot be settled, the absent ones are listed too, as they may be what was misread.
  std::vector<std::string> problems, absent;
  for (int t = 0; t < 2; ++t) {
    ImportTimePoint& tp = plan.timePoints[std::size_t(t)];
    std::array<std::vector<const ImportSeries*>, 3> candidates;
    for (const ImportSeries& s : plan.series) {
      if (!inTimePoint(tp, s)) continue;
      if (std::find(tp.studyUids.begin(), tp.studyUids.end(), s.series.studyInstanceUid) == tp.studyUids.end())
        tp.studyUids.push_back(s.series.studyInstanceUid);
      const int k = roleIndex(s.role);
      if (k >= 0) candidates[std::size_t(k)].push_back(&s);
      else if (s.roleReason != "--role") {
        problems.push_back(tp.date + ": series " + s.series.uid + " fits no role");
      }
    }
    for (int k = 0; k < 3; ++k) {
      const auto& c = candidates[std::size_t(k)];
      if (c.size() == 1) tp.series[std::size_t(k)] = c.front();
      else if (c.empty() && t == 0 && k == SeriesT1) problems.push_back(tp.date + ": no T1 series (the reference of the study)");
      else if (c.empty()) absent.push_back(tp.date + ": no " + std::string(kRoles[k]) + " series");
      else {
        problems.push_back(tp.date + ": " + std::to_string(c.size()) + " " + kRoles[k] + " candidates");
      }
    }
  }
  if (!problems.empty()) {
    problems.insert(problems.end(), absent.begin(), absent.end());
    std::string message = "cannot assign the series roles without guessing (";
    for (std::size_t n = 0; n < problems.size(); ++n) message += (n ? "; " : "") + problems[n];
    message += "); settle them with --role SERIES_UID=T1|T2|PET|none. Series on those dates:";
    for (const ImportSeries& s : plan.series)
      if (inTimePoint(plan.timePoints[0], s) || inTimePoint(plan.timePoints[1], s)) message += "\n" + listingLine(s);
    throw InputError(folder, message);
  }
  for (const std::string& a : absent) plan.notes.push_back(a + ": absent from the study (its tumor index bit stays empty)");

  assignSegmentations(candidates, options, plan);

  // NIfTI masks must lie on their series' grid (resampling a mask is the user's decision).
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) {
      if (!plan.timePoints[std::size_t(t)].series[std::size_t(k)]) continue;
      const ImportSeries& s = *plan.timePoints[std::size_t(t)].series[std::size_t(k)];
      if (s.maskFile.empty()) continue;
      const Geometry mask = readNiftiGeometry(s.maskFile);
      if (!mask.sameGrid(s.series.geometry, 1e-3))
        throw InputError(s.maskFile, "mask grid " + describe(mask) + " differs from its series " + s.series.uid + " (" +
                                         describe(s.series.geometry) + ")");
    }
  if (!options.brainMask.empty()) {
    const ImportSeries& reference = *plan.timePoints[0].series[0];
    const Geometry mask = readNiftiGeometry(options.brainMask);
    if (!mask.sameGrid(reference.series.geometry, 1e-3))
      throw InputError(options.brainMask, "brain mask grid " + describe(mask) + " differs from the reference T1 " + reference.series.uid +
                                              " (" + describe(reference.series.geometry) + ")");
    plan.brainMask = options.brainMask;
    plan.notes.push_back("brain mask of the reference T1: " + options.brainMask);
  }
  for (const ImportSeries& s : plan.series)
    if (!s.maskFile.empty() && roleIndex(s.role) < 0)
      throw InputError(s.maskFile, "--mask names series " + s.series.uid + ", which has no role in the study");

  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) {
      if (!plan.timePoints[std::size_t(t)].series[std::size_t(k)]) continue;
      const ImportSeries& s = *plan.timePoints[std::size_t(t)].series[std::size_t(k)];
      std::string mask = "no mask";
      if (!s.maskFile.empty()) mask = "mask " + s.maskFile;
      else if (s.segmentation >= 0)
        mask = "mask " + plan.segmentations[std::size_t(s.segmentation)].kind + " " +
               plan.segmentations[std::size_t(s.segmentation)].path + " segment " + std::to_string(s.segmentNumber);
      plan.notes.push_back("tp" + std::to_string(t + 1) + " " + plan.timePoints[std::size_t(t)].date + " " + kRoles[k] +
                           ": " + s.series.uid + " \"" + s.series.description + "\" " + s.roleReason + "; " + mask);
    }
  return plan;
}

namespace {

/// A hard link keeps the import instant and costs no space; a copy where the file system
/// refuses (another device, no link support). Either way the source stays untouched.
void linkOrCopy(const std::string& from, const fs::path& to) {
  std::error_code ec;
  fs::create_hard_link(from, to, ec);
  if (!ec) return;
  fs::copy_file(from, to, ec);
  if (ec) throw InputError(from, "cannot copy into the study (" + ec.message() + ")");
}

} // namespace

nlohmann::json writeImportedStudy(const StudyImportPlan& plan, const std::string& outputFolder, ProgressReporter& progress) {
  const std::set<std::string> owned = replaceableStudyFiles(outputFolder, "tumorvis-study");
  PendingFolder pending(outputFolder);
  const fs::path root = pending.temporaryPath();
  nlohmann::json manifest;
  manifest["format"] = "tumorvis-study";
  manifest["version"] = 1;
  manifest["patient"] = {{"name", plan.patientName}, {"id", plan.patientId}};
  manifest["reference"] = {{"timepoint", "tp1"}, {"series", "T1"}};
  manifest["source"] = plan.sourceFolder;
  std::size_t total = 0, done = 0;
  for (const auto& tp : plan.timePoints)
    for (const ImportSeries* s : tp.series)
      if (s) total += s->series.slices.size();
  for (int t = 0; t < 2; ++t) {
    const ImportTimePoint& tp = plan.timePoints[std::size_t(t)];
    const std::string name = "tp" + std::to_string(t + 1);
    const ImportSeries* first = tp.series[SeriesT1];
    for (const ImportSeries* s : tp.series)
      if (!first) first = s;
    nlohmann::json tpJson = {{"name", name},
                             {"date", tp.date},
                             {"dates", tp.dates},
                             {"study_uid", first ? first->series.studyInstanceUid : std::string()},
                             {"study_uids", tp.studyUids},
                             {"series", nlohmann::json::object()}};
    for (int k = 0; k < 3; ++k) {
      if (!tp.series[std::size_t(k)]) continue; // absent from the study
      const ImportSeries& s = *tp.series[std::size_t(k)];
      const std::string folder = name + "/" + kRoles[k];
      fs::create_directories(root / folder);
      std::vector<std::string> files;
      for (const DicomSlice& slice : s.series.slices)
        if (std::find(files.begin(), files.end(), slice.path) == files.end()) files.push_back(slice.path);
      for (std::size_t n = 0; n < files.size(); ++n) {
        char fileName[32];
        std::snprintf(fileName, sizeof fileName, "%04zu.dcm", n + 1);
        linkOrCopy(files[n], root / folder / fileName);
        if (++done % 32 == 0) progress.step(double(done) / double(std::max<std::size_t>(total, 1)), "linking series files");
      }
      nlohmann::json entry = {{"folder", folder},       {"uid", s.series.uid},
                              {"modality", s.series.modality}, {"description", s.series.description},
                              {"role_reason", s.roleReason}};
      const std::string mask = "masks/" + name + "_" + kRoles[k] + ".nii.gz";
      if (!s.maskFile.empty()) {
        fs::create_directories(root / "masks");
        writeNifti(readNiftiMask(s.maskFile), (root / mask).string());
        entry["mask"] = mask;
        entry["mask_source"] = {{"file", fs::absolute(s.maskFile).lexically_normal().string()}, {"kind", "NIfTI"}};
      } else if (s.segmentation >= 0) {
        const SegmentationObject& object = plan.segmentations[std::size_t(s.segmentation)];
        progress.step(double(done) / double(std::max<std::size_t>(total, 1)), "reading " + object.kind);
        std::vector<std::string> warnings;
        const ImageU8 voxels = readSegmentationMask(object, s.segmentNumber, s.series, &warnings);
        fs::create_directories(root / "masks");
        writeNifti(voxels, (root / mask).string());
        std::string label;
        for (const auto& segment : object.segments)
          if (segment.number == s.segmentNumber) label = segment.label;
        entry["mask"] = mask;
        entry["mask_source"] = {{"file", object.path},  {"kind", object.kind},
                                {"sop_instance_uid", object.sopInstanceUid},
                                {"segment", s.segmentNumber}, {"label", label}, {"warnings", warnings}};
      }
      tpJson["series"][kRoles[k]] = entry;
    }
    manifest["timepoints"].push_back(tpJson);
  }
  if (!plan.brainMask.empty()) {
    fs::create_directories(root / "masks");
    writeNifti(readNiftiMask(plan.brainMask), (root / "masks/tp1_brain.nii.gz").string());
    manifest["brain_mask"] = "masks/tp1_brain.nii.gz";
    manifest["brain_mask_source"] = fs::absolute(plan.brainMask).lexically_normal().string();
  }
  nlohmann::json files = nlohmann::json::array({"study.json"});
  for (const std::string& entry : listFolderEntries(root.string()))
    if (!fs::is_directory(root / entry)) files.push_back(entry);
  manifest["files"] = files;
  {
    std::ofstream out(root / "study.json");
    out << manifest.dump(2) << "\n";
    if (!out) throw InputError((root / "study.json").string(), "cannot write");
  }
  pending.commit(owned);
  progress.step(1.0, "done");
  return manifest;
}

} // namespace tv
