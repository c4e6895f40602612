// tumorvis pacs echo|find|get|store --host H --port P --called-aet AET [--calling-aet TUMORVIS] [--timeout S] ...
// Query, retrieve and store against a PACS with DCMTK's DcmSCU (Logic/Pacs).
#include "Arguments.h"
#include "Commands.h"
#include "PacsOptions.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFolder.h"
#include "Pacs/PacsQuery.h"
#include "Pacs/PacsRetrieve.h"
#include "Pacs/PacsStore.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace tv::cli {

namespace {

Arguments parse(int argc, char** argv, std::set<std::string> valued, const std::set<std::string>& flags) {
  const std::set<std::string> common = pacsConnectionOptions();
  valued.insert(common.begin(), common.end());
  return Arguments(argc, argv, 3, valued, flags);
}

bool isDate(const std::string& text) {
  return text.size() == 8 && text.find_first_not_of("0123456789") == std::string::npos;
}

/// "--date FROM-TO" (either end may be empty) or one day "YYYYMMDD".
void parseDateRange(const std::string& text, PacsStudyQuery& query) {
  const std::size_t dash = text.find('-');
  query.dateFrom = dash == std::string::npos ? text : text.substr(0, dash);
  query.dateTo = dash == std::string::npos ? text : text.substr(dash + 1);
  for (const std::string* date : {&query.dateFrom, &query.dateTo})
    if (!date->empty() && !isDate(*date))
      throw UsageError{"--date takes YYYYMMDD, FROM-TO, FROM- or -TO (dates YYYYMMDD), not '" + text + "'"};
  if (query.dateFrom.empty() && query.dateTo.empty()) throw UsageError{"--date needs at least one date"};
  if (!query.dateFrom.empty() && !query.dateTo.empty() && query.dateFrom > query.dateTo)
    throw UsageError{"--date " + text + " ends before it starts"};
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

int runEcho(int argc, char** argv) {
  const Arguments args = parse(argc, argv, {}, {});
  if (!args.positional().empty()) throw UsageError{"pacs echo takes no file"};
  const PacsConnection connection = pacsConnection(args);
  const auto start = std::chrono::steady_clock::now();
  echoPacs(connection);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s answers C-ECHO (%.0f ms)\n", connection.label().c_str(), ms);
  return 0;
}

int runFind(int argc, char** argv) {
  const Arguments args = parse(argc, argv, {"--patient", "--name", "--date", "--modality", "--study"}, {"--json"});
  if (!args.positional().empty()) throw UsageError{"pacs find takes no file"};
  const PacsConnection connection = pacsConnection(args);
  const bool json = args.flag("--json");
  if (const auto study = args.value("--study")) {
    try {
      checkUid(*study, "--study");
    } catch (const InputError& e) {
      throw UsageError{e.what()};
    }
    const std::vector<PacsSeries> series = findSeries(connection, *study);
    if (json) {
      nlohmann::json out = {{"study_uid", *study}, {"series", nlohmann::json::array()}};
      for (const auto& s : series)
        out["series"].push_back({{"series_uid", s.seriesUid}, {"modality", s.modality}, {"description", s.description},
                                 {"number", s.number < 0 ? nlohmann::json() : nlohmann::json(s.number)},
                                 {"instances", s.instanceCount < 0 ? nlohmann::json() : nlohmann::json(s.instanceCount)}});
      std::cout << out.dump(2) << std::endl;
    } else {
      std::printf("%-8s %-8s %-9s %-32s %s\n", "number", "modality", "instances", "description", "series UID");
      for (const auto& s : series)
        std::printf("%-8s %-8s %-9s %-32s %s\n", s.number < 0 ? "" : std::to_string(s.number).c_str(), s.modality.c_str(),
                    s.instanceCount < 0 ? "?" : std::to_string(s.instanceCount).c_str(), s.description.c_str(),
                    s.seriesUid.c_str());
    }
    return 0;
  }
  PacsStudyQuery query;
  query.patientId = args.value("--patient").value_or("");
  query.patientName = args.value("--name").value_or("");
  query.modality = args.value("--modality").value_or("");
  if (!query.modality.empty() && query.modality != "MR" && query.modality != "PT" && query.modality != "CT" &&
      query.modality != "SEG")
    throw UsageError{"--modality takes MR, PT, CT or SEG, not '" + query.modality + "'"};
  if (const auto date = args.value("--date")) parseDateRange(*date, query);
  const std::vector<PacsStudy> studies = findStudies(connection, query);
  if (json) {
    nlohmann::json out = {{"studies", nlohmann::json::array()}};
    for (const auto& s : studies)
      out["studies"].push_back({{"patient_id", s.patientId}, {"patient_name", s.patientName}, {"study_uid", s.studyUid},
                                {"date", s.date}, {"description", s.description}, {"modalities", s.modalities},
                                {"series", s.seriesCount < 0 ? nlohmann::json() : nlohmann::json(s.seriesCount)}});
    std::cout << out.dump(2) << std::endl;
  } else {
    std::printf("%-16s %-24s %-8s %-10s %-6s %-24s %s\n", "patient", "name", "date", "modalities", "series",
                "description", "study UID");
    for (const auto& s : studies)
      std::printf("%-16s %-24s %-8s %-10s %-6s %-24s %s\n", s.patientId.c_str(), s.patientName.c_str(), s.date.c_str(),
                  joined(s.modalities, ",").c_str(), s.seriesCount < 0 ? "?" : std::to_string(s.seriesCount).c_str(),
                  s.description.c_str(), s.studyUid.c_str());
    if (studies.empty()) std::printf("(no study matches)\n");
  }
  return 0;
}

int runGet(int argc, char** argv) {
  const Arguments args = parse(argc, argv, {"--study", "--series", "-o", "--move-to", "--listen"}, {"--json"});
  if (!args.positional().empty() || !args.value("--study") || !args.value("-o"))
    throw UsageError{"pacs get takes --study UID [--series UID] -o DIR"};
  const PacsConnection connection = pacsConnection(args);
  PacsRetrieveRequest request;
  request.studyUid = *args.value("--study");
  request.seriesUid = args.value("--series").value_or("");
  request.outputFolder = *args.value("-o");
  request.moveDestination = args.value("--move-to").value_or("");
  request.listenPort = int(args.integer("--listen", 0, 1, 65535));
  if (request.moveDestination.empty() != (request.listenPort == 0))
    throw UsageError{"--move-to AET and --listen PORT go together (C-MOVE); without both, pacs get uses C-GET"};
  try {
    checkUid(request.studyUid, "--study");
    if (!request.seriesUid.empty()) checkUid(request.seriesUid, "--series");
  } catch (const InputError& e) {
    throw UsageError{e.what()};
  }
  checkOutputFolder(request.outputFolder);

  PacsRetrieve retrieve(connection, request);
  TerminalProgress progress;
  try {
    retrieve.run(progress);
  } catch (const Cancelled&) {
    const PacsRetrieveResult& r = retrieve.result();
    throw CancelledKeeping{"kept the " + std::to_string(r.alreadyPresent + r.received) + " of " +
                           std::to_string(r.expected) + " instances received in " + request.outputFolder +
                           " (the same get fetches the rest)"};
  }
  const PacsRetrieveResult& r = retrieve.result();
  if (args.flag("--json")) {
    std::cout << nlohmann::json{{"study_uid", request.studyUid}, {"expected", r.expected},
                                {"already_present", r.alreadyPresent}, {"received", r.received},
                                {"missing", r.missing}, {"seconds", r.seconds}, {"series_folders", r.seriesFolders}}
                     .dump(2)
              << std::endl;
  } else {
    std::printf("%zu instances of study %s in %s (%zu received in %.1f s, %zu were already there), %zu series\n",
                r.expected, request.studyUid.c_str(), request.outputFolder.c_str(), r.received, r.seconds,
                r.alreadyPresent, r.seriesFolders.size());
  }
  return 0;
}

int runStore(int argc, char** argv) {
  const Arguments args = parse(argc, argv, {}, {"--json"});
  if (args.positional().empty()) throw UsageError{"pacs store takes FILE_OR_DIR..."};
  const PacsConnection connection = pacsConnection(args);
  TerminalProgress progress;
  const std::vector<PacsStoreOutcome> outcomes = storeToPacs(connection, args.positional(), progress);
  std::size_t sent = 0, dicom = 0;
  for (const auto& o : outcomes) {
    sent += o.sent();
    dicom += !o.sopInstanceUid.empty();
  }
  if (args.flag("--json")) {
    nlohmann::json out = {{"instances", nlohmann::json::array()}, {"stored", sent}};
    for (const auto& o : outcomes)
      out["instances"].push_back({{"file", o.file}, {"sop_instance_uid", o.sopInstanceUid},
                                  {"status", o.status == 0xffff ? nlohmann::json() : nlohmann::json(o.status)},
                                  {"stored", o.sent()}, {"message", o.message}});
    std::cout << out.dump(2) << std::endl;
  } else {
    for (const auto& o : outcomes)
      std::printf("%s %s: %s\n", o.sent() ? "stored" : "NOT stored", o.file.c_str(), o.message.c_str());
  }
  if (dicom == 0) throw InputError(args.positional().front(), "no DICOM file to store");
  if (sent < dicom)
    throw InputError(connection.label(), std::to_string(dicom - sent) + " of " + std::to_string(dicom) +
                                             " instances not stored (listed above)");
  return 0;
}

} // namespace

int runPacs(int argc, char** argv) {
  if (argc < 3) throw UsageError{"pacs needs a subcommand: echo, find, get or store"};
  const std::string sub = argv[2];
  if (sub == "echo") return runEcho(argc, argv);
  if (sub == "find") return runFind(argc, argv);
  if (sub == "get") return runGet(argc, argv);
  if (sub == "store") return runStore(argc, argv);
  throw UsageError{"unknown pacs subcommand '" + sub + "' (echo, find, get, store)"};
}

} // namespace tv::cli
