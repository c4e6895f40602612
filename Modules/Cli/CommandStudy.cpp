// tumorvis study import DIR -o STUDY [--role UID=T1|T2|PET|none ...] [--mask UID=FILE ...] [--segment UID=N|LABEL ...]
//   [--brain-mask FILE]
//   [--patient ID] [--reference-date YYYYMMDD] [--followup-date YYYYMMDD] [--json]
// An archive export (any layout of DICOM files) to a study folder that index, stats,
// change, compare and the workstation open unchanged.
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFolder.h"
#include "IO/StudyImport.h"
#include "IO/StudyManifest.h"

#include <nlohmann/json.hpp>

#include <chrono>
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

bool isDate(const std::string& text) {
  return text.size() == 8 && text.find_first_not_of("0123456789") == std::string::npos;
}

int runImport(int argc, char** argv) {
  Arguments args(argc, argv, 3, {"-o", "--role", "--mask", "--segment", "--patient", "--reference-date", "--followup-date", "--brain-mask"},
                 {"--json"});
  if (args.positional().size() != 1 || !args.value("-o")) throw UsageError{"study import takes DIR -o STUDY"};
  StudyImportOptions options;
  options.roles = uidPairs(args, "--role");
  options.masks = uidPairs(args, "--mask");
  options.segments = uidPairs(args, "--segment");
  options.patientId = args.value("--patient").value_or("");
  options.brainMask = args.value("--brain-mask").value_or("");
  options.referenceDate = args.value("--reference-date").value_or("");
  options.followUpDate = args.value("--followup-date").value_or("");
  for (const std::string* date : {&options.referenceDate, &options.followUpDate})
    if (!date->empty() && !isDate(*date)) throw UsageError{"dates are YYYYMMDD, not '" + *date + "'"};
  const std::string output = *args.value("-o");
  checkOutputFolder(output);                       // before any work: a missing or read-only parent,
  replaceableStudyFiles(output, "tumorvis-study"); // or a folder with a user's files, costs nothing

  const auto start = std::chrono::steady_clock::now();
  TerminalProgress progress;
  const StudyImportPlan plan = planStudyImport(args.positional()[0], options, progress);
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
