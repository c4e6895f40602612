#include "Pacs/PacsMoveListener.h"

#include "Core/Error.h"
#include "Pacs/PacsConnection.h"

#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/scp.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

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
    DcmDataset* dataset = nullptr;
    OFCondition cond = receiveSTORERequest(request, context.presentationContextID, dataset);
    if (cond.bad()) {
      delete dataset;
      return cond;
    }
    bool keepGoing = true;
    const Uint16 status = dataset ? onInstance_(*dataset, keepGoing) : Uint16(STATUS_STORE_Error_CannotUnderstand);
    delete dataset;
    if (!keepGoing) stop = true;
    return sendSTOREResponse(context.presentationContextID, request, status);
  }
  OFBool stopAfterConnectionTimeout() override { return stop.load(); }
  OFBool stopAfterCurrentAssociation() override { return stop.load(); }

private:
  Handler onInstance_;
};

namespace {

/// DcmSCP::listen() reports a port it cannot bind only from its thread; trying the port here
/// first gives the user the reason at once. (The port is released before DcmSCP binds it.)
void checkPortFree(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return;
  int yes = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(Uint16(port));
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  if (!ok) throw InputError("--listen " + std::to_string(port), "cannot listen on that port (in use, or below 1024)");
}

} // namespace

PacsMoveListener::PacsMoveListener(const std::string& aeTitle, int port, int timeoutSeconds, Handler onInstance)
    : scp_(std::make_unique<Scp>(std::move(onInstance))), timeoutSeconds_(timeoutSeconds) {
  checkPortFree(port);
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
  thread_ = std::thread([this] { scp_->listen(); });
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
