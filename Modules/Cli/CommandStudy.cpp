// tumorvis study import DIR|--from-pacs STUDY_UID [PACS options] [--cache DIR] -o STUDY [--role UID=T1|T2|PET|none ...] [--mask UID=FILE ...] [--segment UID=N|LABEL ...]
//   [--brain-mask FILE]
//   [--patient ID] [--reference-date YYYYMMDD] [--followup-date YYYYMMDD] [--visit-days N] [--json]
// An archive export (any layout of DICOM files) to a study folder that index, stats,
// change, compare and the workstation open unchanged.
#include "Arguments.h"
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

/// "UID=VALUE" pairs from repeated options, each also allowed as a comma-separated list.
std::map<std::string, std::string> uidPairs(const Arguments& args, const std::string& option) {
  std::map<std::string, std::string> pairs;
  for (const std::string& value : args.values(option)) {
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
std::string retrieveFromPacs(const Arguments& args, ProgressReporter& progress) {
  std::vector<std::string> studies;
  for (const std::string& value : args.values("--from-pacs")) {
    std::istringstream list(value);
    for (std::string uid; std::getline(list, uid, ',');) studies.push_back(uid);
  }
  std::string cache = args.value("--cache").value_or("");
  if (cache.empty()) {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    if ((!xdg || !*xdg) && (!home || !*home)) throw UsageError{"--from-pacs needs --cache DIR (no HOME)"};
    cache = (xdg && *xdg ? std::string(xdg) : std::string(home) + "/.cache") + "/tumorvis/pacs";
  }
  std::string folder;
  for (const std::string& uid : studies) folder += (folder.empty() ? "" : "+") + uid;
  folder = cache + "/" + folder;
  const PacsConnection connection = pacsConnection(args);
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

int runImport(int argc, char** argv) {
  std::set<std::string> valued = {"-o", "--role", "--mask", "--segment", "--patient", "--reference-date",
                                  "--followup-date", "--from-pacs", "--cache", "--visit-days", "--brain-mask"};
  for (const auto& option : pacsConnectionOptions()) valued.insert(option);
  Arguments args(argc, argv, 3, valued, {"--json"});
  const bool fromPacs = args.value("--from-pacs").has_value();
  if (args.positional().size() != (fromPacs ? 0u : 1u) || !args.value("-o"))
    throw UsageError{"study import takes DIR -o STUDY, or --from-pacs STUDY_UID with the PACS options -o STUDY"};
  if (fromPacs) pacsConnection(args); // a bad PACS option is refused before any work
  StudyImportOptions options;
  options.roles = uidPairs(args, "--role");
  options.masks = uidPairs(args, "--mask");
  options.segments = uidPairs(args, "--segment");
  options.patientId = args.value("--patient").value_or("");
  options.brainMask = args.value("--brain-mask").value_or("");
  options.referenceDate = args.value("--reference-date").value_or("");
  options.followUpDate = args.value("--followup-date").value_or("");
  if (auto days = args.value("--visit-days")) options.visitWindowDays = parseInteger(*days, "--visit-days", 0, 365);
  for (const std::string* date : {&options.referenceDate, &options.followUpDate})
    if (!date->empty() && !isDate(*date)) throw UsageError{"dates are YYYYMMDD, not '" + *date + "'"};
  const std::string output = *args.value("-o");
  checkOutputFolder(output);                       // before any work: a missing or read-only parent,
  replaceableStudyFiles(output, "tumorvis-study"); // or a folder with a user's files, costs nothing

  const auto start = std::chrono::steady_clock::now();
  TerminalProgress progress;
  const std::string source = fromPacs ? retrieveFromPacs(args, progress) : args.positional()[0];
  const StudyImportPlan plan = planStudyImport(source, options, progress);
  const nlohmann::json manifest = writeImportedStudy(plan, output, progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (args.flag("--json")) {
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

int runStudy(int argc, char** argv) {
  if (argc < 3) throw UsageError{"study needs a subcommand: import"};
  const std::string sub = argv[2];
  if (sub == "import") return runImport(argc, argv);
  throw UsageError{"unknown study subcommand '" + sub + "' (import)"};
}

} // namespace tv::cli
