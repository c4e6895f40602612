#pragma once
/// Retrieves a study (or one series) from a PACS into a folder, DIR/SERIES_UID/SOP_UID.dcm,
/// each file written as it arrives under a temporary name and renamed when complete, so a
/// file that is there is whole. Before asking, it lists the study's instances (C-FIND at
/// IMAGE level) and skips those already on disk: a second retrieve after a broken one fetches
/// only what is missing.
///
/// C-GET by default (the PACS sends the instances back on the same association: nothing
/// listens here); with `moveDestination` a C-MOVE to that AE title, received by a storage
/// SCP on `listenPort` that listens only while the move runs.
///
/// A broken transfer (the PACS stops, the connection drops, a timeout) keeps the files
/// received and throws InputError saying how many of how many are missing. Cancel through the
/// ProgressReporter: the association is aborted, received files are kept, tv::Cancelled is
/// thrown; result() says what was kept.
#include "Core/Progress.h"
#include "Pacs/PacsConnection.h"
#include "Pacs/PacsQuery.h"

#include <cstddef>
#include <string>
#include <vector>

namespace tv {

struct PacsRetrieveRequest {
  std::string studyUid;
  std::string seriesUid;       ///< empty: the whole study
  std::string outputFolder;
  std::string moveDestination; ///< empty: C-GET
  int listenPort = 0;          ///< for C-MOVE: where our storage SCP listens
};

struct PacsRetrieveResult {
  std::size_t expected = 0;       ///< instances the PACS lists
  std::size_t alreadyPresent = 0; ///< of those, on disk before this retrieve
  std::size_t received = 0;       ///< written by this retrieve
  std::size_t refused = 0;        ///< instances we refused to store (not of the study, bad UID)
  std::size_t missing = 0;        ///< expected and still not on disk
  std::vector<std::string> seriesFolders; ///< one per series, in the PACS's order
  double seconds = 0;
};

class PacsRetrieve {
public:
  PacsRetrieve(const PacsConnection& connection, const PacsRetrieveRequest& request);
  /// Does the retrieve; see above for what it throws. Progress: "received N/M instances".
  const PacsRetrieveResult& run(ProgressReporter& progress = silentProgress());
  const PacsRetrieveResult& result() const { return result_; }

private:
  struct Expected;
  void fetch(const std::vector<PacsInstance>& missing, ProgressReporter& progress);
  std::size_t countMissing(const std::vector<PacsInstance>& expected, std::vector<PacsInstance>* missing) const;

  PacsConnection connection_;
  PacsRetrieveRequest request_;
  PacsRetrieveResult result_;
};

/// Where a retrieved instance is written: FOLDER/SERIES_UID/SOP_UID.dcm.
std::string retrievedInstancePath(const std::string& folder, const PacsInstance& instance);

} // namespace tv
