// tumorvis pacs echo|find|get|store: query, retrieve and store against a PACS with DCMTK's
// DcmSCU (Logic/Pacs). `tumorvis pacs COMMAND --help` lists the options (declared below).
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
#include <tuple>
#include <cstdio>
#include <iostream>

namespace tv::cli {

namespace {

bool isDate(const std::string& text) {
  return text.size() == 8 && text.find_first_not_of("0123456789") == std::string::npos;
}

/// "--date FROM-TO" (either end may be empty) or one day "YYYYMMDD": {from, to}.
std::pair<std::string, std::string> parseDateRange(const std::string& text) {
  const std::size_t dash = text.find('-');
  std::pair<std::string, std::string> range{dash == std::string::npos ? text : text.substr(0, dash),
                                            dash == std::string::npos ? text : text.substr(dash + 1)};
  for (const std::string* date : {&range.first, &range.second})
    if (!date->empty() && !isDate(*date))
      throw UsageError{"--date takes YYYYMMDD, FROM-TO, FROM- or -TO (dates YYYYMMDD), not '" + text + "'"};
  if (range.first.empty() && range.second.empty()) throw UsageError{"--date needs at least one date"};
  if (!range.first.empty() && !range.second.empty() && range.first > range.second)
    throw UsageError{"--date " + text + " ends before it starts"};
  return range;
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

void declareEcho(CLI::App& command, PacsConnectionOptions& o) { declarePacsConnection(command, o, true); }

int runEcho(const PacsConnectionOptions& o) {
  const PacsConnection connection = pacsConnection(o);
  const auto start = std::chrono::steady_clock::now();
  echoPacs(connection);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s answers C-ECHO (%.0f ms)\n", connection.label().c_str(), ms);
  return 0;
}

struct FindOptions {
  PacsConnectionOptions pacs;
  PacsStudyQuery query;
  std::pair<std::string, std::string> dates; ///< --date: from, to (either may be empty)
  std::optional<std::string> study;
  bool json = false;
};

void declareFind(CLI::App& command, FindOptions& o) {
  declarePacsConnection(command, o.pacs, true);
  addText(command, "--patient", "ID", o.query.patientId, "studies of this PatientID");
  addText(command, "--name", "PATTERN", o.query.patientName, "studies whose PatientName matches (DICOM wildcards: DOE^J*)");
  addParsed(command, "--date", "FROM-TO", o.dates, parseDateRange, "study dates: YYYYMMDD, FROM-TO, FROM- or -TO");
  addChoice(command, "--modality", "MODALITY", o.query.modality, {"MR", "PT", "CT", "SEG"}, "studies with a series of this modality");
  addText(command, "--study", "UID", o.study, "instead: the series of this study");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int runFind(const FindOptions& o) {
  const PacsConnection connection = pacsConnection(o.pacs);
  const bool json = o.json;
  if (const auto study = o.study) {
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
  PacsStudyQuery query = o.query;
  std::tie(query.dateFrom, query.dateTo) = o.dates;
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

struct GetOptions {
  PacsConnectionOptions pacs;
  PacsRetrieveRequest request;
  bool json = false;
};

void declareGet(CLI::App& command, GetOptions& o) {
  declarePacsConnection(command, o.pacs, true);
  addText(command, "--study", "UID", o.request.studyUid, "the study to retrieve")->required();
  addText(command, "--series", "UID", o.request.seriesUid, "only this series of it");
  addText(command, "-o", "DIR", o.request.outputFolder, "files go to DIR/SERIES_UID/SOP_INSTANCE_UID.dcm; a second get fetches only what is missing")
      ->required();
  addText(command, "--move-to", "AET", o.request.moveDestination, "C-MOVE to this AE title (this host, --listen PORT) instead of C-GET");
  addInteger(command, "--listen", "PORT", o.request.listenPort, 1, 65535, "with --move-to: the port the storage SCP listens on during the move")
      ->default_str("");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int runGet(const GetOptions& o) {
  const PacsConnection connection = pacsConnection(o.pacs);
  PacsRetrieveRequest request = o.request;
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
  if (o.json) {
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

struct StoreOptions {
  PacsConnectionOptions pacs;
  std::vector<std::string> files;
  bool json = false;
};

void declareStore(CLI::App& command, StoreOptions& o) {
  declarePacsConnection(command, o.pacs, true);
  addPositionals(command, "FILE_OR_DIR", o.files, "DICOM Part 10 files, or folders searched recursively");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int runStore(const StoreOptions& options) {
  const PacsConnection connection = pacsConnection(options.pacs);
  TerminalProgress progress;
  const std::vector<PacsStoreOutcome> outcomes = storeToPacs(connection, options.files, progress);
  std::size_t sent = 0, dicom = 0;
  for (const auto& o : outcomes) {
    sent += o.sent();
    dicom += !o.sopInstanceUid.empty();
  }
  if (options.json) {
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
  if (dicom == 0) throw InputError(options.files.front(), "no DICOM file to store");
  if (sent < dicom)
    throw InputError(connection.label(), std::to_string(dicom - sent) + " of " + std::to_string(dicom) +
                                             " instances not stored (listed above)");
  return 0;
}

} // namespace

void addPacsCommands(CommandTable& table) {
  CLI::App& pacs = table.group(table.top(), "pacs", "query, retrieve and store against a PACS (DCMTK DcmSCU)");
  table.add(pacs, "echo", "C-ECHO; exit 0 when the PACS answers", declareEcho, runEcho);
  table.add(pacs, "find", "C-FIND (Study Root) at study level, or the series of one study (--study)", declareFind, runFind);
  table.add(pacs, "get", "C-GET (or C-MOVE) of a study or one series into DIR", declareGet, runGet);
  table.add(pacs, "store", "C-STORE of DICOM files; each instance's status reported", declareStore, runStore);
}

} // namespace tv::cli
