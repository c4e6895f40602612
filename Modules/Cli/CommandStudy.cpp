// tumorvis study import: an archive export (any layout of DICOM files), or studies retrieved
// from a PACS, to a study folder that index, stats, change, compare and the workstation open
// unchanged. `tumorvis study import --help` lists the options (declared below).
#include "Commands.h"
#include "PacsOptions.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFolder.h"
#include "IO/StudyImport.h"
#include "IO/StudyManifest.h"
#include "Pacs/PacsRetrieve.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace tv::cli {

namespace {

struct ImportOptions {
  std::optional<std::string> folder;
  std::string output;
  std::vector<std::string> roles, masks, segments, fromPacs;
  std::string patientId, brainMask, referenceDate, followUpDate;
  std::optional<std::string> cache;
  std::optional<int> visitDays;
  PacsConnectionOptions pacs;
  bool json = false;
};

/// "UID=VALUE" pairs from repeated options, each also allowed as a comma-separated list.
std::map<std::string, std::string> uidPairs(const std::vector<std::string>& values, const std::string& option) {
  std::map<std::string, std::string> pairs;
  for (const std::string& value : values) {
    std::istringstream list(value);
    for (std::string item; std::getline(list, item, ',');) {
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
        throw UsageError{option + " takes SERIES_UID=VALUE, not '" + item + "'"};
      pairs[item.substr(0, eq)] = item.substr(eq + 1);
    }
  }
  return pairs;
}

/// --from-pacs UID[,UID...] (repeatable; one PACS study per visit): the studies are retrieved
/// (C-GET) into one cache folder, by default $XDG_CACHE_HOME/tumorvis/pacs/UID[+UID...]
/// (~/.cache/...), which a later import of the same studies reuses: only missing instances
/// are fetched again. Returns the folder to import from.
std::string retrieveFromPacs(const ImportOptions& o, ProgressReporter& progress) {
  std::vector<std::string> studies;
  for (const std::string& value : o.fromPacs) {
    std::istringstream list(value);
    for (std::string uid; std::getline(list, uid, ',');) studies.push_back(uid);
  }
  std::string cache = o.cache.value_or("");
  if (cache.empty()) {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    if ((!xdg || !*xdg) && (!home || !*home)) throw UsageError{"--from-pacs needs --cache DIR (no HOME)"};
    cache = (xdg && *xdg ? std::string(xdg) : std::string(home) + "/.cache") + "/tumorvis/pacs";
  }
  std::string folder;
  for (const std::string& uid : studies) folder += (folder.empty() ? "" : "+") + uid;
  folder = cache + "/" + folder;
  const PacsConnection connection = pacsConnection(o.pacs);
  for (const std::string& uid : studies) {
    PacsRetrieveRequest request;
    request.studyUid = uid;
    request.outputFolder = folder; // series UIDs are unique: the studies share the folder
    PacsRetrieve(connection, request).run(progress);
  }
  return folder;
}

bool isDate(const std::string& text) {
  return text.size() == 8 && text.find_first_not_of("0123456789") == std::string::npos;
}

void declareImport(CLI::App& command, ImportOptions& o) {
  CLI::Option* folder = addText(command, "DIR", "", o.folder, "the archive folder (any layout; a DICOMDIR is not needed)");
  CLI::Option* pacs = addRepeated(command, "--from-pacs", "STUDY_UID[,UID...]", o.fromPacs,
                                  "instead of DIR: the visits (one PACS study each) retrieved by C-GET, then imported");
  folder->excludes(pacs);
  declarePacsConnection(command, o.pacs, false);
  addText(command, "--cache", "DIR", o.cache, "with --from-pacs: the retrieval's folder (default $XDG_CACHE_HOME/tumorvis/pacs/UID+UID)");
  addText(command, "-o", "STUDY", o.output, "the study folder (replaced only when it holds nothing but its study.json's files)")
      ->required();
  addRepeated(command, "--role", "UID=T1|T2|PET|none", o.roles, "a series' role, settling what the headers leave open");
  addRepeated(command, "--segment", "UID=N|LABEL", o.segments, "the segment of a SEG or RTSTRUCT of several to use as that series' mask");
  addRepeated(command, "--mask", "UID=FILE.nii.gz", o.masks, "a series' mask from a NIfTI file");
  addText(command, "--patient", "ID", o.patientId, "the patient, when the folder holds several");
  addText(command, "--reference-date", "YYYYMMDD", o.referenceDate, "the baseline visit's date");
  addText(command, "--followup-date", "YYYYMMDD", o.followUpDate, "the follow-up visit's date");
  addInteger(command, "--visit-days", "N", o.visitDays, 0, 365, "days of acquisition dates that make one visit");
  addText(command, "--brain-mask", "FILE", o.brainMask, "the baseline T1's brain mask (NIfTI), listed in study.json");
  addFlag(command, "--json", o.json, "the manifest as JSON on stdout");
}

int runImport(const ImportOptions& o) {
  const bool fromPacs = !o.fromPacs.empty();
  if (fromPacs == bool(o.folder))
    throw UsageError{"study import takes DIR -o STUDY, or --from-pacs STUDY_UID with the PACS options -o STUDY"};
  if (fromPacs) pacsConnection(o.pacs); // a bad PACS option is refused before any work
  StudyImportOptions options;
  options.roles = uidPairs(o.roles, "--role");
  options.masks = uidPairs(o.masks, "--mask");
  options.segments = uidPairs(o.segments, "--segment");
  options.patientId = o.patientId;
  options.brainMask = o.brainMask;
  options.referenceDate = o.referenceDate;
  options.followUpDate = o.followUpDate;
  if (o.visitDays) options.visitWindowDays = *o.visitDays;
  for (const std::string* date : {&options.referenceDate, &options.followUpDate})
    if (!date->empty() && !isDate(*date)) throw UsageError{"dates are YYYYMMDD, not '" + *date + "'"};
  const std::string& output = o.output;
  checkOutputFolder(output);                       // before any work: a missing or read-only parent,
  replaceableStudyFiles(output, "tumorvis-study"); // or a folder with a user's files, costs nothing

  const auto start = std::chrono::steady_clock::now();
  TerminalProgress progress;
  const std::string source = fromPacs ? retrieveFromPacs(o, progress) : *o.folder;
  const StudyImportPlan plan = planStudyImport(source, options, progress);
  const nlohmann::json manifest = writeImportedStudy(plan, output, progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    std::cout << manifest.dump(2) << std::endl;
  } else {
    std::printf("study of %s (%s) written to %s in %.1f s\n", plan.patientId.c_str(), plan.patientName.c_str(),
                output.c_str(), seconds);
    for (const auto& note : plan.notes) std::printf("  %s\n", note.c_str());
  }
  if (!plan.skipped.empty())
    std::fprintf(stderr, "study import: %zu files skipped (not DICOM images), e.g. %s\n", plan.skipped.size(),
                 plan.skipped.front().c_str());
  return 0;
}

} // namespace

void addStudyCommands(CommandTable& table) {
  CLI::App& study = table.group(table.top(), "study", "bring a patient in: an archive export or PACS studies to a study folder");
  table.add(study, "import", "an archive folder of DICOM files (or PACS studies) to a study folder with the sample's manifest",
            declareImport, runImport);
}

} // namespace tv::cli
