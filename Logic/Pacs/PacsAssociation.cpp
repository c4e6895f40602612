#include "Pacs/PacsAssociation.h"

#include "Core/Error.h"
#include "IO/DicomCodecs.h"

#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/assoc.h>
#include <dcmtk/dcmnet/diutil.h>

#include <cctype>
#include <cstdio>
#include <memory>

namespace tv {

namespace {

/// DcmSCU keeps the A-ASSOCIATE-RJ parameters to itself (it only logs them), so on a rejection
/// we ask once more with DCMTK's association layer, which hands them out, to tell the user why.
std::string rejectionReason(const PacsConnection& c) {
  T_ASC_Network* net = nullptr;
  disableNagleForDicom();
  if (ASC_initializeNetwork(NET_REQUESTOR, 0, c.timeoutSeconds, &net).bad()) return "";
  T_ASC_Parameters* params = nullptr;
  std::string reason;
  if (ASC_createAssociationParameters(&params, ASC_DEFAULTMAXPDU).good()) {
    ASC_setAPTitles(params, c.callingAet.c_str(), c.calledAet.c_str(), nullptr);
    const std::string peer = c.host + ":" + std::to_string(c.port);
    ASC_setPresentationAddresses(params, "localhost", peer.c_str());
    const char* syntaxes[] = {UID_LittleEndianImplicitTransferSyntax};
    ASC_addPresentationContext(params, 1, UID_VerificationSOPClass, syntaxes, 1);
    T_ASC_Association* assoc = nullptr;
    const OFCondition cond = ASC_requestAssociation(net, params, &assoc);
    if (cond == DUL_ASSOCIATIONREJECTED) {
      T_ASC_RejectParameters rejection;
      ASC_getRejectParameters(params, &rejection);
      OFString text;
      ASC_printRejectParameters(text, &rejection);
      for (char ch : std::string(text.c_str())) reason += ch == '\n' ? ';' : ch;
      if (reason.find(';') != std::string::npos) reason.insert(reason.find(';') + 1, " ");
    } else if (cond.good()) {
      ASC_releaseAssociation(assoc);
    }
    if (assoc != nullptr) {
      if (assoc->params == params) params = nullptr;
      ASC_destroyAssociation(&assoc);
    }
    if (params != nullptr) ASC_destroyAssociationParameters(&params);
  }
  ASC_dropNetwork(&net);
  return reason;
}

std::string lowerFirst(std::string text) {
  if (!text.empty()) text[0] = char(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

} // namespace

PacsAssociation::PacsAssociation(const PacsConnection& connection) : connection_(connection) {
  registerDicomCodecs(); // also silences DCMTK's own log lines: errors are reported here, once
  validatePacsConnection(connection);
  disableNagleForDicom();
  setPeerHostName(connection.host.c_str());
  setPeerPort(Uint16(connection.port));
  setPeerAETitle(connection.calledAet.c_str());
  setAETitle(connection.callingAet.c_str());
  // Non-blocking DIMSE: every wait for a message ends after the timeout instead of hanging on a
  // PACS that stopped answering.
  setDIMSEBlockingMode(DIMSE_NONBLOCKING);
  setDIMSETimeout(Uint32(connection.timeoutSeconds));
  setACSETimeout(Uint32(connection.timeoutSeconds));
  setConnectionTimeout(Sint32(connection.timeoutSeconds));
  setProgressNotificationMode(OFFalse);
}

PacsAssociation::~PacsAssociation() {
  if (isConnected()) closeAssociation(DCMSCU_ABORT_ASSOCIATION);
}

void PacsAssociation::propose(const std::string& abstractSyntax, const std::vector<std::string>& transferSyntaxes,
                              T_ASC_SC_ROLE role) {
  OFList<OFString> syntaxes;
  if (transferSyntaxes.empty()) {
    syntaxes.push_back(UID_LittleEndianExplicitTransferSyntax);
    syntaxes.push_back(UID_LittleEndianImplicitTransferSyntax);
  }
  for (const auto& syntax : transferSyntaxes) syntaxes.push_back(syntax.c_str());
  addPresentationContext(abstractSyntax.c_str(), syntaxes, role);
}

void PacsAssociation::proposeStorageForRetrieve() {
  // A C-GET association carries the storage contexts too (at most 128 in all), so only the
  // classes Tumorvis reads or a neuro-oncology study holds, not DCMTK's whole list.
  static const char* const images[] = {UID_MRImageStorage, UID_PositronEmissionTomographyImageStorage,
                                       UID_CTImageStorage, UID_EnhancedMRImageStorage};
  static const char* const others[] = {UID_EnhancedPETImageStorage, UID_EnhancedCTImageStorage,
                                       UID_LegacyConvertedEnhancedMRImageStorage,
                                       UID_LegacyConvertedEnhancedPETImageStorage,
                                       UID_LegacyConvertedEnhancedCTImageStorage, UID_SegmentationStorage,
                                       UID_RTStructureSetStorage, UID_SecondaryCaptureImageStorage,
                                       UID_MultiframeGrayscaleByteSecondaryCaptureImageStorage,
                                       UID_MultiframeGrayscaleWordSecondaryCaptureImageStorage,
                                       UID_RawDataStorage, UID_SpatialRegistrationStorage,
                                       UID_GrayscaleSoftcopyPresentationStateStorage, UID_BasicTextSRStorage,
                                       UID_EnhancedSRStorage, UID_ComprehensiveSRStorage,
                                       UID_KeyObjectSelectionDocumentStorage, UID_EncapsulatedPDFStorage};
  // The compressed syntaxes DCMTK decodes, in a second context of the image classes: the PACS
  // then sends what it holds without transcoding.
  const std::vector<std::string> compressed = {UID_JPEGProcess14SV1TransferSyntax, UID_JPEGLSLosslessTransferSyntax,
                                               UID_RLELosslessTransferSyntax, UID_JPEGProcess1TransferSyntax,
                                               UID_JPEGProcess2_4TransferSyntax};
  for (const char* sop : images) {
    propose(sop, {}, ASC_SC_ROLE_SCP);
    propose(sop, compressed, ASC_SC_ROLE_SCP);
  }
  for (const char* sop : others) propose(sop, {}, ASC_SC_ROLE_SCP);
}

void PacsAssociation::open() {
  OFCondition cond = initNetwork();
  if (cond.bad()) fail("cannot start the network", cond);
  cond = negotiateAssociation();
  if (cond == DUL_ASSOCIATIONREJECTED) {
    const std::string reason = rejectionReason(connection_);
    throw InputError(connection_.label(), "association rejected" + (reason.empty() ? "" : ": " + reason));
  }
  if (cond == NET_EC_NoAcceptablePresentationContexts)
    throw InputError(connection_.label(), "the PACS accepted none of the services asked for");
  if (cond.bad()) fail("cannot connect", cond);
}

T_ASC_PresentationContextID PacsAssociation::contextFor(const std::string& abstractSyntax, const std::string& service) {
  const T_ASC_PresentationContextID id = findAnyPresentationContextID(abstractSyntax.c_str(), "");
  if (id == 0) throw InputError(connection_.label(), "the PACS does not offer " + service + " to " + connection_.callingAet);
  return id;
}

void PacsAssociation::close() {
  if (!isConnected()) return;
  if (releaseAssociation().bad() && isConnected()) closeAssociation(DCMSCU_ABORT_ASSOCIATION);
}

void PacsAssociation::abort() {
  if (isConnected()) closeAssociation(DCMSCU_ABORT_ASSOCIATION);
}

void PacsAssociation::fail(const std::string& what, const OFCondition& condition) const {
  std::string reason = condition.text();
  if (condition == DIMSE_NODATAAVAILABLE || condition == DUL_READTIMEOUT ||
      reason.find("imeout") != std::string::npos)
    reason = "no answer within " + std::to_string(connection_.timeoutSeconds) + " s";
  else if (condition == DUL_PEERABORTEDASSOCIATION || condition == DUL_PEERREQUESTEDRELEASE)
    reason = "the PACS closed the connection";
  else if (reason.find("Connection refused") != std::string::npos)
    reason = "connection refused (is the PACS running on that port?)";
  else
    reason = lowerFirst(reason);
  throw InputError(connection_.label(), what + ": " + reason);
}

OFCondition PacsAssociation::handleSTORERequest(const T_ASC_PresentationContextID, DcmDataset* incomingObject,
                                                OFBool& continueCGETSession, Uint16& cStoreReturnStatus) {
  if (incomingObject == nullptr) return DIMSE_NULLKEY;
  // DcmSCU hands over the dataset ("takes ownership, i.e. deletes it after processing",
  // scu.h): without this every received instance stayed in memory (58 MB in one test get,
  // a whole study's pixels on a real PACS), found by LeakSanitizer in the sanitized suite.
  const std::unique_ptr<DcmDataset> owned(incomingObject);
  if (!onInstance) {
    cStoreReturnStatus = STATUS_STORE_Refused_OutOfResources;
    return EC_Normal;
  }
  bool keepGoing = true;
  cStoreReturnStatus = onInstance(*incomingObject, keepGoing);
  if (!keepGoing) continueCGETSession = OFFalse;
  return EC_Normal;
}

std::string dimseStatusText(Uint16 status) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04x", unsigned(status));
  std::string text = hex;
  if (status == STATUS_Success) return text + " success";
  if ((status & 0xf000) == 0xb000) return text + " warning";
  if (status == STATUS_STORE_Refused_OutOfResources || (status & 0xff00) == 0xa700) return text + " refused: out of resources";
  if ((status & 0xff00) == 0xa900) return text + " error: data set does not match SOP class";
  if ((status & 0xf000) == 0xc000) return text + " error: cannot understand";
  if (status == 0x0122) return text + " refused: SOP class not supported";
  if (status == 0x0124) return text + " refused: not authorized";
  if (status == STATUS_Pending || status == 0xff01) return text + " pending";
  return text + " failure";
}

} // namespace tv
