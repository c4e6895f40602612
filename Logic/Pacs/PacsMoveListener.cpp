#include "Pacs/PacsMoveListener.h"

#include "Core/Error.h"
#include "Pacs/PacsConnection.h"

#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/scp.h>

#include <chrono>

namespace tv {

class PacsMoveListener::Scp : public DcmSCP {
public:
  explicit Scp(Handler onInstance) : onInstance_(std::move(onInstance)) {}
  std::atomic<bool> stop{false};

protected:
  OFCondition handleIncomingCommand(T_DIMSE_Message* message, const DcmPresentationContextInfo& context) override {
    if (message->CommandField != DIMSE_C_STORE_RQ) return DcmSCP::handleIncomingCommand(message, context);
    T_DIMSE_C_StoreRQ& request = message->msg.CStoreRQ;
    DcmDataset* received = nullptr;
    OFCondition cond = receiveSTORERequest(request, context.presentationContextID, received);
    const std::unique_ptr<DcmDataset> dataset(received); // ours on every path, a throwing handler too
    if (cond.bad()) return cond;
    bool keepGoing = true;
    const Uint16 status = dataset ? onInstance_(*dataset, keepGoing) : Uint16(STATUS_STORE_Error_CannotUnderstand);
    if (!keepGoing) stop = true;
    return sendSTOREResponse(context.presentationContextID, request, status);
  }
  OFBool stopAfterConnectionTimeout() override { return stop.load(); }
  OFBool stopAfterCurrentAssociation() override { return stop.load(); }

private:
  Handler onInstance_;
};

PacsMoveListener::PacsMoveListener(const std::string& aeTitle, int port, int timeoutSeconds, Handler onInstance)
    : scp_(std::make_unique<Scp>(std::move(onInstance))), timeoutSeconds_(timeoutSeconds) {
  disableNagleForDicom();
  scp_->setAETitle(aeTitle.c_str());
  scp_->setPort(Uint16(port));
  scp_->setConnectionBlockingMode(DUL_NOBLOCK);
  scp_->setConnectionTimeout(1); // how often the listener looks whether it should stop
  scp_->setDIMSEBlockingMode(DIMSE_NONBLOCKING);
  scp_->setDIMSETimeout(Uint32(timeoutSeconds));
  scp_->setACSETimeout(Uint32(timeoutSeconds));
  scp_->setHostLookupEnabled(OFFalse);
  OFList<OFString> syntaxes;
  for (const char* s : {UID_LittleEndianExplicitTransferSyntax, UID_LittleEndianImplicitTransferSyntax,
                        UID_JPEGProcess14SV1TransferSyntax, UID_JPEGLSLosslessTransferSyntax,
                        UID_RLELosslessTransferSyntax, UID_JPEGProcess1TransferSyntax,
                        UID_JPEGProcess2_4TransferSyntax})
    syntaxes.push_back(s);
  scp_->addPresentationContext(UID_VerificationSOPClass, syntaxes);
  for (int i = 0; i < numberOfDcmLongSCUStorageSOPClassUIDs; ++i)
    scp_->addPresentationContext(dcmLongSCUStorageSOPClassUIDs[i], syntaxes);
  // The port is open before the C-MOVE is sent (the PACS connects at once); a port in use or
  // below 1024 is reported here, in the caller's thread.
  const OFCondition opened = scp_->openListenPort();
  if (opened.bad())
    throw InputError("--listen " + std::to_string(port), std::string("cannot listen on that port: ") + opened.text());
  thread_ = std::thread([this] { scp_->acceptAssociations(); });
}

PacsMoveListener::~PacsMoveListener() {
  scp_->stop = true;
  if (thread_.joinable()) thread_.join();
}

void PacsMoveListener::finish(std::size_t wanted, const std::size_t& received, ProgressReporter& progress) {
  // The PACS answers the C-MOVE after its sub-operations, but its storage association may
  // still be closing; wait for the last instances, bounded.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeoutSeconds_);
  while (received < wanted && std::chrono::steady_clock::now() < deadline && !progress.cancelRequested())
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  scp_->stop = true;
  if (thread_.joinable()) thread_.join();
}

} // namespace tv
