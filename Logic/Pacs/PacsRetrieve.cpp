#include "Pacs/PacsRetrieve.h"

#include "Core/Error.h"
#include "IO/DicomAttributes.h"
#include "Pacs/PacsAssociation.h"
#include "Pacs/PacsMoveListener.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>

namespace fs = std::filesystem;

namespace tv {

namespace {

/// At most this many SOP instance UIDs in one IMAGE-level request (a list match): small
/// enough for any PACS's identifier, large enough that a partial series needs few requests.
constexpr std::size_t kUidsPerRequest = 100;

bool isUid(const std::string& uid) {
  try {
    checkUid(uid, "uid");
    return true;
  } catch (const InputError&) {
    return false;
  }
}

std::string joinUids(const std::vector<PacsInstance>& instances, std::size_t from, std::size_t to) {
  std::string list;
  for (std::size_t i = from; i < to; ++i) list += (i > from ? "\\" : "") + instances[i].sopInstanceUid;
  return list;
}

} // namespace

std::string retrievedInstancePath(const std::string& folder, const PacsInstance& instance) {
  return (fs::path(folder) / instance.seriesUid / (instance.sopInstanceUid + ".dcm")).string();
}

PacsRetrieve::PacsRetrieve(const PacsConnection& connection, const PacsRetrieveRequest& request)
    : connection_(connection), request_(request) {
  validatePacsConnection(connection);
  checkUid(request.studyUid, "--study");
  if (!request.seriesUid.empty()) checkUid(request.seriesUid, "--series");
  if (!request.moveDestination.empty() && (request.listenPort < 1 || request.listenPort > 65535))
    throw InputError("--listen", "a C-MOVE needs the port to receive on (1..65535)");
}

std::size_t PacsRetrieve::countMissing(const std::vector<PacsInstance>& expected,
                                       std::vector<PacsInstance>* missing) const {
  std::size_t count = 0;
  for (const auto& instance : expected) {
    std::error_code error;
    if (fs::is_regular_file(retrievedInstancePath(request_.outputFolder, instance), error)) continue;
    ++count;
    if (missing) missing->push_back(instance);
  }
  return count;
}

const PacsRetrieveResult& PacsRetrieve::run(ProgressReporter& progress) {
  const auto start = std::chrono::steady_clock::now();
  result_ = {};
  progress.step(0, "listing instances");
  std::vector<PacsInstance> expected = findInstances(connection_, request_.studyUid, request_.seriesUid);
  // A PACS answer is not trusted as a file name: only real UIDs become folders and files.
  for (const auto& instance : expected)
    if (!isUid(instance.seriesUid) || !isUid(instance.sopInstanceUid))
      throw InputError(connection_.label(), "the PACS listed an instance with an invalid UID ('" +
                                                instance.seriesUid + "', '" + instance.sopInstanceUid + "')");
  if (expected.empty())
    throw InputError(connection_.label(), "no instance of " +
                                              (request_.seriesUid.empty() ? "study " + request_.studyUid
                                                                          : "series " + request_.seriesUid) +
                                              " on the PACS");
  result_.expected = expected.size();
  std::set<std::string> seen;
  for (const auto& instance : expected)
    if (seen.insert(instance.seriesUid).second)
      result_.seriesFolders.push_back((fs::path(request_.outputFolder) / instance.seriesUid).string());

  std::vector<PacsInstance> missing;
  result_.alreadyPresent = expected.size() - countMissing(expected, &missing);
  if (!missing.empty()) {
    std::error_code error;
    fs::create_directories(request_.outputFolder, error);
    if (error) throw InputError(request_.outputFolder, "cannot create the folder: " + error.message());
    try {
      fetch(missing, progress);
    } catch (const InputError& e) {
      // The connection broke or the PACS stopped answering: keep what arrived, say what is missing.
      result_.missing = countMissing(expected, nullptr);
      result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      throw InputError(connection_.label(),
                       "transfer broken with " + std::to_string(result_.missing) + " of " +
                           std::to_string(result_.expected) + " instances missing (the " +
                           std::to_string(result_.expected - result_.missing) + " received are kept in " +
                           request_.outputFolder + "; the same get fetches the rest): " + e.problem());
    }
  }
  result_.missing = countMissing(expected, nullptr);
  result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result_.missing > 0)
    throw InputError(connection_.label(), std::to_string(result_.missing) + " of " + std::to_string(result_.expected) +
                                              " instances missing after the retrieve (the PACS sent " +
                                              std::to_string(result_.received) + "; " +
                                              std::to_string(result_.refused) + " refused); the same get retries");
  progress.report(1, "received " + std::to_string(result_.expected) + "/" + std::to_string(result_.expected) + " instances");
  return result_;
}

void PacsRetrieve::fetch(const std::vector<PacsInstance>& missing, ProgressReporter& progress) {
  // Requests: the whole study or series when nothing of it is here (one identifier), else the
  // missing instances of each series as UID lists.
  std::map<std::string, std::vector<PacsInstance>> bySeries;
  for (const auto& instance : missing) bySeries[instance.seriesUid].push_back(instance);
  std::vector<DcmDataset> requests;
  auto newRequest = [&](const char* level, const std::string& series) -> DcmDataset& {
    requests.emplace_back();
    DcmDataset& keys = requests.back();
    keys.putAndInsertString(DCM_QueryRetrieveLevel, level);
    keys.putAndInsertString(DCM_StudyInstanceUID, request_.studyUid.c_str());
    if (!series.empty()) keys.putAndInsertString(DCM_SeriesInstanceUID, series.c_str());
    return keys;
  };
  if (result_.alreadyPresent == 0) {
    if (request_.seriesUid.empty()) newRequest("STUDY", "");
    else newRequest("SERIES", request_.seriesUid);
  } else {
    for (const auto& [series, instances] : bySeries)
      for (std::size_t from = 0; from < instances.size(); from += kUidsPerRequest) {
        const std::size_t to = std::min(instances.size(), from + kUidsPerRequest);
        newRequest("IMAGE", series).putAndInsertString(DCM_SOPInstanceUID, joinUids(instances, from, to).c_str());
      }
  }

  bool cancelled = false;
  const std::size_t total = result_.expected;
  // Every instance the PACS sends, from C-GET or the C-MOVE listener, is written here.
  auto store = [&](DcmDataset& instance, bool& keepGoing) -> Uint16 {
    if (progress.cancelRequested()) {
      cancelled = true;
      keepGoing = false;
      return STATUS_STORE_Refused_OutOfResources;
    }
    const PacsInstance id{dicom::getString(instance, DCM_SeriesInstanceUID),
                          dicom::getString(instance, DCM_SOPInstanceUID)};
    if (dicom::getString(instance, DCM_StudyInstanceUID) != request_.studyUid || !isUid(id.seriesUid) ||
        !isUid(id.sopInstanceUid)) {
      ++result_.refused;
      return STATUS_STORE_Error_DataSetDoesNotMatchSOPClass;
    }
    const fs::path final = retrievedInstancePath(request_.outputFolder, id);
    const fs::path partial = final.parent_path() / ("." + id.sopInstanceUid + ".part");
    std::error_code error;
    fs::create_directories(final.parent_path(), error);
    E_TransferSyntax syntax = instance.getCurrentXfer();
    if (syntax == EXS_Unknown) syntax = EXS_LittleEndianExplicit;
    DcmFileFormat file(&instance, OFTrue);
    if (error || file.saveFile(partial.c_str(), syntax).bad()) {
      fs::remove(partial, error);
      ++result_.refused;
      return STATUS_STORE_Refused_OutOfResources;
    }
    fs::rename(partial, final, error);
    if (error) {
      fs::remove(partial, error);
      ++result_.refused;
      return STATUS_STORE_Refused_OutOfResources;
    }
    ++result_.received;
    const std::size_t have = result_.alreadyPresent + result_.received;
    progress.report(double(have) / double(total), "received " + std::to_string(have) + "/" + std::to_string(total) + " instances");
    return STATUS_Success;
  };

  const bool move = !request_.moveDestination.empty();
  const char* model = move ? UID_MOVEStudyRootQueryRetrieveInformationModel : UID_GETStudyRootQueryRetrieveInformationModel;
  PacsAssociation association(connection_);
  association.propose(model);
  if (!move) association.proposeStorageForRetrieve();
  association.onInstance = store;
  std::unique_ptr<PacsMoveListener> listener;
  if (move) listener = std::make_unique<PacsMoveListener>(connection_.callingAet, request_.listenPort,
                                                          connection_.timeoutSeconds, store);
  association.open();
  const T_ASC_PresentationContextID context = association.contextFor(model, move ? "C-MOVE" : "C-GET");
  for (DcmDataset& keys : requests) {
    OFList<RetrieveResponse*> responses;
    const OFCondition cond = move ? association.sendMOVERequest(context, request_.moveDestination.c_str(), &keys, &responses)
                                  : association.sendCGETRequest(context, &keys, &responses);
    Uint16 finalStatus = STATUS_Success;
    for (RetrieveResponse* response : responses) {
      finalStatus = response->m_status;
      delete response;
    }
    // A cancel may also end a wait early (the signal interrupts it): then it is a cancel too.
    if (cancelled || progress.cancelRequested()) {
      association.abort();
      throw Cancelled();
    }
    if (cond.bad()) association.fail(move ? "C-MOVE failed" : "C-GET failed", cond);
    if (finalStatus != STATUS_Success && (finalStatus & 0xf000) != 0xb000 && finalStatus != STATUS_Pending)
      throw InputError(connection_.label(), std::string(move ? "C-MOVE" : "C-GET") + " refused: " + dimseStatusText(finalStatus));
  }
  association.close();
  if (listener) listener->finish(result_.expected - result_.alreadyPresent, result_.received, progress);
}

} // namespace tv
