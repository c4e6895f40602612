#include "Pacs/PacsStore.h"

#include "Core/Error.h"
#include "IO/DicomCodecs.h"
#include "Pacs/PacsAssociation.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fs = std::filesystem;

namespace tv {

namespace {

struct Candidate {
  std::string file, sopClass, sopInstance, transferSyntax;
};

std::vector<std::string> filesUnder(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code error;
    if (fs::is_directory(path, error)) {
      std::vector<std::string> inFolder;
      for (fs::recursive_directory_iterator it(path, error), end; !error && it != end; it.increment(error))
        if (it->is_regular_file(error)) inFolder.push_back(it->path().string());
      if (error) throw InputError(path, "cannot read the folder: " + error.message());
      std::sort(inFolder.begin(), inFolder.end());
      files.insert(files.end(), inFolder.begin(), inFolder.end());
    } else if (fs::is_regular_file(path, error)) {
      files.push_back(path);
    } else {
      throw InputError(path, "no such file or folder");
    }
  }
  return files;
}

/// C-STORE sends DICOM Part 10 files (128-byte preamble, "DICM"); anything else beside them in
/// a folder (NIfTI masks, JSON) is listed as not DICOM without being parsed.
bool hasPart10Preamble(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.seekg(128);
  in.read(magic, 4);
  return in.good() && std::string(magic, 4) == "DICM";
}

} // namespace

std::vector<PacsStoreOutcome> storeToPacs(const PacsConnection& connection, const std::vector<std::string>& paths,
                                          ProgressReporter& progress) {
  validatePacsConnection(connection);
  registerDicomCodecs(); // DCMTK's parser warnings stay off stderr; outcomes say what happened
  std::vector<PacsStoreOutcome> outcomes;
  std::vector<Candidate> candidates;
  std::vector<std::size_t> outcomeOf; // candidate -> outcome index
  const std::vector<std::string> files = filesUnder(paths);
  for (std::size_t i = 0; i < files.size(); ++i) {
    progress.step(0.1 * double(i) / double(files.size()), "reading files");
    PacsStoreOutcome outcome;
    outcome.file = files[i];
    if (!hasPart10Preamble(files[i])) {
      outcome.message = "not a DICOM file (no DICM preamble), not sent";
      outcomes.push_back(outcome);
      continue;
    }
    DcmFileFormat file;
    // The header is enough to propose the right contexts; pixel data is read again when sent.
    if (file.loadFile(files[i].c_str(), EXS_Unknown, EGL_noChange, 4096).bad()) {
      outcome.message = "not DICOM, not sent";
      outcomes.push_back(outcome);
      continue;
    }
    OFString sopClass, sopInstance, syntax;
    file.getMetaInfo()->findAndGetOFString(DCM_MediaStorageSOPClassUID, sopClass);
    file.getMetaInfo()->findAndGetOFString(DCM_MediaStorageSOPInstanceUID, sopInstance);
    file.getMetaInfo()->findAndGetOFString(DCM_TransferSyntaxUID, syntax);
    if (sopClass.empty()) file.getDataset()->findAndGetOFString(DCM_SOPClassUID, sopClass);
    if (sopInstance.empty()) file.getDataset()->findAndGetOFString(DCM_SOPInstanceUID, sopInstance);
    if (syntax.empty()) syntax = DcmXfer(file.getDataset()->getOriginalXfer()).getXferID();
    outcome.sopInstanceUid = sopInstance.c_str();
    if (sopClass.empty() || sopInstance.empty()) {
      outcome.message = "no SOP class or instance UID, not sent";
      outcomes.push_back(outcome);
      continue;
    }
    candidates.push_back({files[i], sopClass.c_str(), sopInstance.c_str(), syntax.c_str()});
    outcomeOf.push_back(outcomes.size());
    outcomes.push_back(outcome);
  }
  if (candidates.empty()) return outcomes;

  PacsAssociation association(connection);
  // One context per SOP class and transfer syntax found (uncompressed ones together), at
  // most 128 in all: DCMTK's limit per association.
  std::set<std::pair<std::string, std::string>> contexts;
  for (const auto& c : candidates) {
    const bool uncompressed = c.transferSyntax == UID_LittleEndianExplicitTransferSyntax ||
                              c.transferSyntax == UID_LittleEndianImplicitTransferSyntax ||
                              c.transferSyntax == UID_BigEndianExplicitTransferSyntax;
    contexts.insert({c.sopClass, uncompressed ? "" : c.transferSyntax});
  }
  if (contexts.size() > 128)
    throw InputError(paths.front(), "more than 128 kinds of SOP class and transfer syntax: store them in parts");
  for (const auto& [sopClass, syntax] : contexts)
    association.propose(sopClass, syntax.empty() ? std::vector<std::string>{} : std::vector<std::string>{syntax});
  association.open();

  bool broken = false;
  std::string brokenReason;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    PacsStoreOutcome& outcome = outcomes[outcomeOf[i]];
    if (broken) {
      outcome.message = "not sent: " + brokenReason;
      continue;
    }
    progress.step(0.1 + 0.9 * double(i) / double(candidates.size()),
                  "sending " + std::to_string(i + 1) + "/" + std::to_string(candidates.size()));
    Uint16 status = 0xffff;
    const OFCondition cond = association.sendSTORERequest(0, candidates[i].file.c_str(), nullptr, status);
    if (cond.bad()) {
      if (!association.isConnected()) {
        broken = true;
        try {
          association.fail("C-STORE failed", cond);
        } catch (const InputError& e) {
          brokenReason = e.problem();
        }
        outcome.message = "not sent: " + brokenReason;
      } else {
        outcome.message = std::string("not sent: ") + cond.text();
      }
      continue;
    }
    outcome.status = status;
    outcome.message = dimseStatusText(status);
  }
  association.close();
  progress.report(1, "sent");
  return outcomes;
}

} // namespace tv
