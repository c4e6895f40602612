#pragma once
/// C-STORE of DICOM files to a PACS (a `seg export` result, a series folder): every file
/// under the paths given (folders recursively) is read, the presentation contexts of their
/// SOP classes and transfer syntaxes proposed on one association, and each instance sent
/// with its status reported. Files that are not DICOM are listed, not sent.
#include "Core/Progress.h"
#include "Pacs/PacsConnection.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tv {

struct PacsStoreOutcome {
  std::string file;
  std::string sopInstanceUid;
  std::uint16_t status = 0xffff; ///< DIMSE status of the PACS's answer (0 success, 0xBxxx warning)
  std::string message;           ///< "0x0000 success", "not DICOM: ...", "not sent: ..."
  bool sent() const { return status == 0 || (status & 0xf000) == 0xb000; }
};

/// Throws InputError for a PACS that cannot be reached or a path that does not exist; a
/// refused instance is an outcome, not an exception. A broken connection marks the rest "not sent".
std::vector<PacsStoreOutcome> storeToPacs(const PacsConnection& connection, const std::vector<std::string>& paths,
                                          ProgressReporter& progress = silentProgress());

} // namespace tv
