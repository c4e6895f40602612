#pragma once
/// One DICOM association with a PACS, on DCMTK's DcmSCU: the presentation contexts a caller
/// asks for, every network step bounded by the connection's timeout (non-blocking DIMSE), and
/// failures turned into one-line InputErrors naming the PACS ("AET@host:port: connection
/// refused", "... association rejected: Called AE Title Not Recognized", "... no answer
/// within 10 s"). C-STORE sub-operations of a C-GET go to `onInstance`.
#include "Pacs/PacsConnection.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmnet/scu.h>

#include <functional>
#include <string>
#include <vector>

namespace tv {

class PacsAssociation : public DcmSCU {
public:
  explicit PacsAssociation(const PacsConnection& connection);
  ~PacsAssociation() override;

  const PacsConnection& connection() const { return connection_; }

  /// Proposes `abstractSyntax` with `transferSyntaxes` (default: explicit and implicit
  /// little endian). ASC_SC_ROLE_SCP for storage classes the PACS sends back in a C-GET.
  void propose(const std::string& abstractSyntax, const std::vector<std::string>& transferSyntaxes = {},
               T_ASC_SC_ROLE role = ASC_SC_ROLE_DEFAULT);
  /// Proposes the storage classes Tumorvis reads (MR, PET, CT, their enhanced forms, SEG,
  /// RTSTRUCT, secondary capture, ...) in the SCP role, for C-GET.
  void proposeStorageForRetrieve();

  /// Connects and negotiates; throws InputError as described above.
  void open();
  /// The presentation context accepted for `abstractSyntax`; throws InputError when the PACS
  /// accepted none (it does not offer that service to us).
  T_ASC_PresentationContextID contextFor(const std::string& abstractSyntax, const std::string& service);
  /// Releases the association (an abort when the release fails).
  void close();
  /// Aborts the association at once (cancel, broken transfer).
  void abort();

  /// Throws InputError "LABEL: WHAT: REASON" for a failed DCMTK condition.
  [[noreturn]] void fail(const std::string& what, const OFCondition& condition) const;

  /// Receives each instance of a C-GET; returns the C-STORE status to answer with, and may
  /// clear `keepGoing` to stop the session (cancel).
  std::function<Uint16(DcmDataset& instance, bool& keepGoing)> onInstance;

protected:
  OFCondition handleSTORERequest(const T_ASC_PresentationContextID presID, DcmDataset* incomingObject,
                                 OFBool& continueCGETSession, Uint16& cStoreReturnStatus) override;

private:
  PacsConnection connection_;
};

/// The status of a DIMSE response as text: "0x0000 success", "0xa700 refused: out of resources".
std::string dimseStatusText(Uint16 status);

} // namespace tv
